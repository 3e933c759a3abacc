#include "bullet_soft_solver.hpp"

#include <BulletSoftBody/btSoftBody.h>

namespace lahaut::bullet {

namespace {

bool links_only(const btSoftBody& b) {
  return b.m_clusters.size() == 0 && b.m_anchors.size() == 0 && b.m_rcontacts.size() == 0 &&
         b.m_scontacts.size() == 0 && b.m_cfg.viterations == 0 && b.m_cfg.diterations == 0;
}

// btSoftBody::solveConstraints without its cluster passes (which do nothing here).
void solve_links(btSoftBody& b) {
  for (int i = 0, n = b.m_links.size(); i < n; ++i) {
    btSoftBody::Link& l = b.m_links[i];
    l.m_c3 = l.m_n[1]->m_q - l.m_n[0]->m_q;
    l.m_c2 = 1 / (l.m_c3.length2() * l.m_c0);
  }
  if (b.m_cfg.piterations <= 0) return;
  for (int it = 0; it < b.m_cfg.piterations; ++it) {
    const btScalar ti = it / static_cast<btScalar>(b.m_cfg.piterations);
    for (int s = 0; s < b.m_cfg.m_psequence.size(); ++s)
      btSoftBody::getSolver(b.m_cfg.m_psequence[s])(&b, 1, ti);
  }
  const btScalar vc = b.m_sst.isdt * (1 - b.m_cfg.kDP);
  for (int i = 0, n = b.m_nodes.size(); i < n; ++i) {
    btSoftBody::Node& node = b.m_nodes[i];
    node.m_v = (node.m_x - node.m_q) * vc;
    node.m_f = btVector3(0, 0, 0);
  }
}

}  // namespace

void LeanSoftBodySolver::solveConstraints(btScalar) {
  for (int i = 0; i < m_softBodySet.size(); ++i) {
    btSoftBody& b = *m_softBodySet[i];
    if (!b.isActive()) continue;
    if (links_only(b))
      solve_links(b);
    else
      b.solveConstraints();
  }
}

void LeanSoftBodySolver::updateSoftBodies() {
  for (int i = 0; i < m_softBodySet.size(); ++i) {
    btSoftBody& b = *m_softBodySet[i];
    if (b.isActive() && (b.m_faces.size() > 0 || b.m_tetras.size() > 0)) b.integrateMotion();
  }
}

}  // namespace lahaut::bullet
