// Curtains: Bullet patches (soft bodies), each of its own size, hung from rods on the house. Structural, shear and
// bending links each get their own material; the top row is pinned to the rod; gravity, drag and
// the wind pressure S (w . n) n are applied per node from forces.hpp.
#include <BulletSoftBody/btSoftBodyHelpers.h>

#include <algorithm>
#include <cmath>

#include "bullet_convert.hpp"
#include "bullet_materials.hpp"
#include "bullet_scene.hpp"
#include "forces.hpp"

namespace lahaut::bullet {

namespace {

Vec3 rod_offset(const CurtainSpec& c, const Curtain& cu, int col) {
  const int cols = std::max(2, c.cols);
  return {-0.5 * cu.size.x + cu.size.x * col / (cols - 1), 0.0, 0.0};
}

// Node normals from the grid's central differences (one-sided at the border). Its sign does
// not matter: the wind pressure has n twice.
btVector3 grid_normal(const btSoftBody& cloth, int rows, int cols, int row, int col) {
  auto at = [&](int r, int c) -> const btVector3& { return cloth.m_nodes[r * cols + c].m_x; };
  const btVector3 across = at(row, std::min(col + 1, cols - 1)) - at(row, std::max(col - 1, 0));
  const btVector3 down = at(std::min(row + 1, rows - 1), col) - at(std::max(row - 1, 0), col);
  btVector3 n = across.cross(down);
  const btScalar len = n.length();
  return len > btScalar(1e-12) ? n / len : btVector3(0, 0, 1);
}

}  // namespace

void apply_curtain_materials(Scene& s) {
  const CurtainSpec& c = s.spec.curtains;
  auto k = [&](double stiffness) {
    return static_cast<btScalar>(pbd_stiffness(stiffness, c.particle_mass, s.h, kClothIterations));
  };
  for (Curtain& cu : s.curtains) {
    cu.structural->m_kLST = k(c.stiffness);
    cu.shear->m_kLST = k(c.shear_stiffness);
    cu.bend->m_kLST = k(c.bend_stiffness);
    cu.cloth->updateLinkConstants();
  }
  s.curtain_info->m_gravity = btVector3(0, static_cast<btScalar>(-c.gravity), 0);
}

void create_curtains(Scene& s) {
  const CurtainSpec& c = s.spec.curtains;
  const int rows = std::max(2, c.rows), cols = std::max(2, c.cols);
  const Vec3 house = house_base(s);
  const int count = std::min<int>(c.count, static_cast<int>(c.rods.size()));
  for (int i = 0; i < count; ++i) {
    Curtain cu;
    cu.rod = c.rods[i];
    cu.size = c.size_of(i);
    const Vec3 rod = house + cu.rod;
    const Vec3 half_x{0.5 * cu.size.x, 0.0, 0.0}, drop{0.0, -cu.size.y, 0.0};
    // corner00 -> corner10 along the rod, corner01 below corner00: node index = row * cols + col.
    cu.cloth.reset(btSoftBodyHelpers::CreatePatch(
        *s.curtain_info, to_bt(rod - half_x), to_bt(rod + half_x), to_bt(rod - half_x + drop),
        to_bt(rod + half_x + drop), cols, rows, 0, false));
    btSoftBody& cloth = *cu.cloth;
    cu.structural = cloth.m_materials[0];
    cu.shear = cloth.appendMaterial();
    cu.bend = cloth.appendMaterial();
    for (btSoftBody::Material* m : {cu.shear, cu.bend}) {
      m->m_kLST = 1;
      m->m_kAST = 1;
      m->m_kVST = 1;
    }
    auto idx = [cols](int r, int col) { return r * cols + col; };
    for (int r = 0; r < rows; ++r) {
      for (int col = 0; col < cols; ++col) {
        if (r + 1 < rows && col + 1 < cols) {
          cloth.appendLink(idx(r, col), idx(r + 1, col + 1), cu.shear);
          cloth.appendLink(idx(r, col + 1), idx(r + 1, col), cu.shear);
        }
        if (col + 2 < cols) cloth.appendLink(idx(r, col), idx(r, col + 2), cu.bend);
        if (r + 2 < rows) cloth.appendLink(idx(r, col), idx(r + 2, col), cu.bend);
      }
    }
    const btScalar im = static_cast<btScalar>(1.0 / std::max(1e-9, c.particle_mass));
    for (int n = 0; n < rows * cols; ++n)
      cloth.m_nodes[n].m_im = n < cols ? 0 : im;  // top row pinned
    cloth.m_cfg.piterations = kClothIterations;
    cloth.m_cfg.viterations = 0;
    cloth.m_cfg.diterations = 0;
    cloth.m_cfg.kDP = 0;         // drag is a force (-mu v)
    cloth.m_cfg.collisions = 0;  // touches nothing, not even itself
    cloth.updateConstants();     // rest lengths from the flat patch
    cloth.m_bUpdateRtCst = false;
    cloth.setActivationState(DISABLE_DEACTIVATION);
    s.world->addSoftBody(&cloth, kClothGroup, 0);
    s.curtains.push_back(std::move(cu));
  }
  apply_curtain_materials(s);
}

void apply_curtain_forces(Scene& s) {
  const CurtainSpec& c = s.spec.curtains;
  const int rows = std::max(2, c.rows), cols = std::max(2, c.cols);
  const Vec3 w = s.gusts.wind(s.spec.air.wind, house_base(s), s.time) - house_velocity(s);
  for (Curtain& cu : s.curtains) {
    const double cell = (cu.size.x / (cols - 1)) * (cu.size.y / (rows - 1));
    btSoftBody& cloth = *cu.cloth;
    for (int r = 1; r < rows; ++r) {
      for (int col = 0; col < cols; ++col) {
        const int i = r * cols + col;
        const Vec3 n = to_vec(grid_normal(cloth, rows, cols, r, col));
        const Vec3 f = forces::cloth_wind(cell, w, n) * c.wind_scale -
                       c.damping * to_vec(cloth.m_nodes[i].m_v);
        cloth.addForce(to_bt(f), i);
      }
    }
  }
}

void pin_curtains(Scene& s) {
  const CurtainSpec& c = s.spec.curtains;
  const int cols = std::max(2, c.cols);
  const Vec3 house = house_base(s);
  const btVector3 v = to_bt(house_velocity(s));
  for (Curtain& cu : s.curtains) {
    for (int col = 0; col < cols; ++col) {
      btSoftBody::Node& node = cu.cloth->m_nodes[col];
      node.m_x = to_bt(house + cu.rod + rod_offset(c, cu, col));
      node.m_v = v;
    }
  }
}

}  // namespace lahaut::bullet
