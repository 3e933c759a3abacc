// `lahaut compare`: the same scene flown by both backends under the same scripted controls
// (sim/scripted_controls.hpp: lift-off, boost, release of a third of the balloons, coast), their
// steps interleaved so that both see the same machine load. Writes DIR/compare.csv (one row per
// step and backend), DIR/summary.md (speed, accuracy, stability and how far the trajectories
// part, side by side) and DIR/compare.png (tools/plot_compare.py through Debian's python3 with
// matplotlib; skipped, and said so, where that is missing). With --fidelity it also runs the
// closed-form cases on both backends (compare_fidelity.hpp): alone, it prints their table (text
// or --json) and flies nothing; with --out, it prints the table too and summary.md gains their
// section beside the speed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands/child_process.hpp"
#include "commands/commands.hpp"
#include "commands/compare_fidelity.hpp"
#include "commands/pending_file.hpp"
#include "commands/scene_options.hpp"
#include "physics/forces.hpp"
#include "physics/scene_error.hpp"
#include "sim/scripted_controls.hpp"
#include "sim/simulation.hpp"

namespace lahaut::cli {

namespace {

struct CompareOptions {
  SceneOptions scene;
  double seconds = 30.0;
  std::string out;
  bool with_plain = false;
  bool no_plot = false;
  bool fidelity = false;
  bool json = false;
  std::string python = "/usr/bin/python3";
  std::string plot_script;
};

struct Row {
  long step;
  double time;
  const char* phase;
  glm::vec3 x, v;
  StepStats s;
};

struct Run {
  std::string name;
  std::unique_ptr<Simulation> sim;
  std::vector<Row> rows;
  double wall_s = 0.0;
};

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string default_plot_script() {
  return (std::filesystem::path(LAHAUT_ASSET_DIR).parent_path() / "tools" / "plot_compare.py").string();
}

void write_csv_header(std::ostream& out) {
  out << "backend,step,time,phase,house_x,house_y,house_z,house_vx,house_vy,house_vz,balloons_attached,"
         "balloons_free,max_string_stretch,max_penetration,max_penetration_ratio,kinetic_energy,step_ms,"
         "contacts,strings_awake,diverged\n";
}

void write_csv_row(std::ostream& out, const std::string& backend, const Row& r) {
  out << backend << ',' << r.step << ',' << r.time << ',' << r.phase << ',' << r.x.x << ',' << r.x.y << ','
      << r.x.z << ',' << r.v.x << ',' << r.v.y << ',' << r.v.z << ',' << r.s.balloons_attached << ','
      << r.s.balloons_free << ',' << r.s.max_string_stretch << ',' << r.s.max_penetration << ','
      << r.s.max_penetration_ratio << ',' << r.s.kinetic_energy << ',' << r.s.step_ms << ',' << r.s.contacts
      << ',' << r.s.strings_awake << ',' << (r.s.diverged ? 1 : 0) << '\n';
}

// ---- summary ---------------------------------------------------------------------------------

std::string fmt(double v, int precision = 3) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << v;
  return s.str();
}

std::vector<double> ms_of(const Run& r) {
  std::vector<double> ms;
  for (const Row& row : r.rows) ms.push_back(row.s.step_ms);
  return ms;
}

// The row at (or the last before) a step; the runs are as long as their backends lasted.
const Row* row_at(const Run& r, long step) {
  if (r.rows.empty()) return nullptr;
  const long i = std::clamp<long>(step, 0, static_cast<long>(r.rows.size()) - 1);
  return &r.rows[static_cast<size_t>(i)];
}

template <class F>
double max_of(const Run& r, F f, double from_time = -1.0) {
  double m = 0.0;
  for (const Row& row : r.rows)
    if (row.time > from_time) m = std::max(m, f(row));
  return m;
}

void table_row(std::ostream& out, const std::string& label, const std::vector<std::string>& cells) {
  out << "| " << label;
  for (const auto& c : cells) out << " | " << c;
  out << " |\n";
}

template <class F>
void metric(std::ostream& out, const std::vector<Run>& runs, const std::string& label, F f) {
  std::vector<std::string> cells;
  for (const Run& r : runs) cells.push_back(f(r));
  table_row(out, label, cells);
}

struct Difference {
  double max_dy = 0.0, rms_dy = 0.0, max_dx = 0.0, final_dx = 0.0, max_dv = 0.0;
};

Difference difference(const Run& a, const Run& b) {
  Difference d;
  const size_t n = std::min(a.rows.size(), b.rows.size());
  double sum = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Row &ra = a.rows[i], &rb = b.rows[i];
    const double dy = std::abs(ra.x.y - rb.x.y);
    d.max_dy = std::max(d.max_dy, dy);
    sum += dy * dy;
    const double dx = glm::length(ra.x - rb.x);
    d.max_dx = std::max(d.max_dx, dx);
    d.final_dx = dx;
    d.max_dv = std::max(d.max_dv, static_cast<double>(glm::length(ra.v - rb.v)));
  }
  d.rms_dy = n ? std::sqrt(sum / n) : 0.0;
  return d;
}

// The model's equilibrium for the balloons still attached at the end of `sim`'s run, each with
// its own lift factor (forces::balloon_lift_factor: canopy.size_by_height makes the bottom's
// smaller balloons lift less; 1 each when off). Seed model: H ln(lift sum_i f_i / W). Tethers:
// the closed form over each balloon's height above the house (forces::tethers_equilibrium_altitude).
double stated_equilibrium(const SceneSpec& spec, const Simulation& sim) {
  const WorldSnapshot& snap = sim.snapshot();
  std::vector<double> heights, factors;
  double units = 0.0;
  for (const BalloonView& b : snap.balloons) {
    if (!b.attached) continue;
    heights.push_back(b.position.y - snap.house_position.y);
    factors.push_back(forces::balloon_lift_factor(spec, b.radius));
    units += factors.back();
  }
  if (forces::lift_by_tethers(spec)) return forces::tethers_equilibrium_altitude(spec, heights, factors);
  return forces::equilibrium_altitude(spec, static_cast<int>(heights.size()), units);
}

void write_summary(std::ostream& out, const SceneSpec& spec, const ScriptedControls& script, double seconds,
                   const std::vector<Run>& runs, const std::string& plot_note,
                   const std::vector<fidelity::Result>* closed_forms) {
  const double dt = spec.dt;
  const double t1 = script.boost_step() * dt, t2 = script.release_step() * dt;
  out << "# lahaut compare: scene `" << spec.name << "`\n\n";
  out << spec.balloons.count << " balloons, " << fmt(seconds, 1) << " s simulated in steps of " << fmt(dt, 4)
      << " s, seed " << spec.seed << ". The same scripted controls on every backend: lift-off with the motor off "
      << "for t < " << fmt(t1, 1) << " s, a boost along +x at the thrust cap (" << fmt(spec.thrust.max, 2)
      << ") until " << fmt(t2, 1) << " s, then a third of the attached balloons released and a coast to the "
      << "end. Steps are interleaved (one step of each backend in turn), so both see the same load on the "
      << "machine; times are wall milliseconds of `Backend::step` on this machine.\n\n";

  std::vector<std::string> header;
  for (const Run& r : runs) header.push_back("`" + r.name + "`");
  auto head = [&](const std::string& title) {
    out << "## " << title << "\n\n";
    table_row(out, "", header);
    out << "|---";
    for (size_t i = 0; i < runs.size(); ++i) out << "|---:";
    out << "|\n";
  };

  head("Speed");
  metric(out, runs, "median ms per step", [](const Run& r) { return fmt(median(ms_of(r)), 2); });
  metric(out, runs, "p95 ms per step", [](const Run& r) { return fmt(percentile(ms_of(r), 0.95), 2); });
  metric(out, runs, "max ms per step", [](const Run& r) {
    const auto ms = ms_of(r);
    return fmt(ms.empty() ? 0.0 : *std::max_element(ms.begin(), ms.end()), 1);
  });
  metric(out, runs, "steps per second (median)", [](const Run& r) {
    const double m = median(ms_of(r));
    return fmt(m > 0 ? 1000.0 / m : 0.0, 1);
  });
  metric(out, runs, "simulated seconds per wall second", [&](const Run& r) {
    return fmt(r.wall_s > 0 ? r.rows.size() * dt / r.wall_s : 0.0, 2);
  });
  out << "\n";
  auto ratio_line = [&](const std::string& a, const std::string& b) {
    const Run *ra = nullptr, *rb = nullptr;
    for (const Run& r : runs) {
      if (r.name == a) ra = &r;
      if (r.name == b) rb = &r;
    }
    if (!ra || !rb) return;
    const double ma = median(ms_of(*ra)), mb = median(ms_of(*rb));
    out << "Median time ratio " << a << "/" << b << ": **" << fmt(mb > 0 ? ma / mb : 0.0, 2) << "**.\n";
  };
  const std::vector<std::string> offered = backend_names();
  ratio_line(offered[1], offered[0]);  // bullet/custom
  for (const std::string& ref : reference_backend_names()) ratio_line(ref, reference_of(ref));
  out << "\n";
  if (closed_forms) write_fidelity_section(out, *closed_forms);

  head("Accuracy");
  metric(out, runs, "max string stretch (bound 2%)",
         [](const Run& r) { return fmt(100.0 * max_of(r, [](const Row& x) { return x.s.max_string_stretch; }), 3) + " %"; });
  metric(out, runs, "max balloon overlap, % of the smaller radius (bound 5%)", [](const Run& r) {
    return fmt(100.0 * max_of(r, [](const Row& x) { return x.s.max_penetration_ratio; }), 2) + " %";
  });
  metric(out, runs, "... after the first second", [](const Run& r) {
    return fmt(100.0 * max_of(r, [](const Row& x) { return x.s.max_penetration_ratio; }, 1.0), 2) + " %";
  });
  metric(out, runs, "max balloon overlap, scene units",
         [](const Run& r) { return fmt(max_of(r, [](const Row& x) { return x.s.max_penetration; }), 4); });
  {
    const Row* end = runs.empty() ? nullptr : row_at(runs[0], static_cast<long>(runs[0].rows.size()) - 1);
    const int attached = end ? end->s.balloons_attached : 0;
    metric(out, runs, "final altitude (model's equilibrium for the " + std::to_string(attached) + " left: " +
                          fmt(runs.empty() ? spec.ground.height : stated_equilibrium(spec, *runs[0].sim), 2) + ")",
           [](const Run& r) { return r.rows.empty() ? std::string("-") : fmt(r.rows.back().x.y, 3); });
  }
  out << "\n";

  head("Stability");
  metric(out, runs, "diverged", [](const Run& r) {
    if (r.rows.empty() || !r.rows.back().s.diverged) return std::string("no");
    return "**yes** at t = " + fmt(r.rows.back().time, 2) + " s: " + r.rows.back().s.divergence;
  });
  metric(out, runs, "steps run", [](const Run& r) { return std::to_string(r.rows.size()); });
  metric(out, runs, "max kinetic energy",
         [](const Run& r) { return fmt(max_of(r, [](const Row& x) { return x.s.kinetic_energy; }), 1); });
  metric(out, runs, "final kinetic energy",
         [](const Run& r) { return r.rows.empty() ? std::string("-") : fmt(r.rows.back().s.kinetic_energy, 1); });
  metric(out, runs, "max house speed",
         [](const Run& r) { return fmt(max_of(r, [](const Row& x) { return static_cast<double>(glm::length(x.v)); }), 3); });
  out << "\n";

  head("Scripted events");
  const long last = script.steps() - 1;
  metric(out, runs, "altitude at t = 0 / " + fmt(t1, 1) + " / " + fmt(t2, 1) + " / " + fmt(seconds, 1) + " s",
         [&](const Run& r) {
           std::string s;
           for (long k : {0L, script.boost_step() - 1, script.release_step() - 1, last}) {
             const Row* row = row_at(r, k);
             s += (s.empty() ? "" : " / ") + (row ? fmt(row->x.y, 2) : std::string("-"));
           }
           return s;
         });
  metric(out, runs, "x at t = " + fmt(t1, 1) + " / " + fmt(t2, 1) + " / " + fmt(seconds, 1) + " s (boost along +x)",
         [&](const Run& r) {
           std::string s;
           for (long k : {script.boost_step() - 1, script.release_step() - 1, last}) {
             const Row* row = row_at(r, k);
             s += (s.empty() ? "" : " / ") + (row ? fmt(row->x.x, 2) : std::string("-"));
           }
           return s;
         });
  metric(out, runs, "balloons attached before / after the release", [&](const Run& r) {
    const Row* before = row_at(r, script.release_step() - 1);
    const Row* after = row_at(r, script.release_step());
    return (before ? std::to_string(before->s.balloons_attached) : "-") + " / " +
           (after ? std::to_string(after->s.balloons_attached) : "-");
  });
  out << "\n";

  if (runs.size() >= 2) {
    out << "## Trajectories' difference (house, against `" << runs[0].name << "`)\n\n";
    std::vector<std::string> h;
    for (size_t i = 1; i < runs.size(); ++i) h.push_back("`" + runs[i].name + "`");
    table_row(out, "", h);
    out << "|---";
    for (size_t i = 1; i < runs.size(); ++i) out << "|---:";
    out << "|\n";
    std::vector<Difference> d;
    for (size_t i = 1; i < runs.size(); ++i) d.push_back(difference(runs[0], runs[i]));
    auto line = [&](const std::string& label, double Difference::*m) {
      std::vector<std::string> cells;
      for (const auto& x : d) cells.push_back(fmt(x.*m, 3));
      table_row(out, label, cells);
    };
    line("max altitude difference", &Difference::max_dy);
    line("RMS altitude difference", &Difference::rms_dy);
    line("max position difference", &Difference::max_dx);
    line("final position difference", &Difference::final_dx);
    line("max velocity difference", &Difference::max_dv);
    out << "\n";
  }

  out << "## Files\n\n`compare.csv`: one row per step and backend. " << plot_note << "\n";
}

// Runs the plot script; returns a sentence for the summary.
std::string plot(const CompareOptions& o, const std::filesystem::path& csv, const std::filesystem::path& png,
                 const std::string& scene) {
  if (o.no_plot) return "No plot (--no-plot).";
  const std::string script = o.plot_script.empty() ? default_plot_script() : o.plot_script;
  if (!std::filesystem::exists(o.python)) return "Plot skipped: " + o.python + " not found.";
  if (!std::filesystem::exists(script)) return "Plot skipped: " + script + " not found.";
  ExitStatus status;
  try {
    status = run_program({o.python, script, csv.string(), png.string(), scene});  // no shell between
  } catch (const std::exception& e) {
    return "Plot failed (" + std::string(e.what()) + ").";
  }
  if (status.ok() && std::filesystem::exists(png)) return "`compare.png`: altitude, stretch, overlap and step time.";
  if (status.exited && status.code == 3)
    return "Plot skipped: " + o.python + " has no matplotlib (Debian: python3-matplotlib).";
  return "Plot failed (" + o.python + " " + script + " " + status.describe() + ").";
}

}  // namespace

void add_compare_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "fly a scene on both backends under the same scripted controls; write CSV, summary and plot");
  add_scene_options(*cmd, o->scene, "up");
  cmd->remove_option(cmd->get_option("--backend"));
  cmd->add_option("--seconds", o->seconds, "simulated seconds T (lift-off to T/3, boost to 2T/3, then release)")
      ->check(in_range(0.1, 1e6))
      ->capture_default_str();
  cmd->add_option("--out", o->out, "directory for compare.csv, summary.md and compare.png (required unless --fidelity)");
  cmd->add_flag("--with-plain", o->with_plain,
                "also fly " + join(reference_backend_names()) + ", Bullet used with its defaults");
  cmd->add_flag("--no-plot", o->no_plot, "write the CSV and the summary only");
  CLI::Option* fid = cmd->add_flag("--fidelity", o->fidelity,
                                   "run the closed-form cases on both backends and print their table; with "
                                   "--out, add it to summary.md too (exit 1 when one is outside its bound)");
  CLI::Option* json = cmd->add_flag("--json", o->json, "with --fidelity alone: print the table as one JSON object");
  json->needs(fid);
  cmd->add_option("--python", o->python, "python with matplotlib, for the plot")->capture_default_str();
  cmd->add_option("--plot-script", o->plot_script, "plot script (default: the repository's tools/plot_compare.py)");
  cmd->callback([o, &exit_code, cmd, fid, json] {
    if (o->out.empty() && !o->fidelity) throw CLI::RequiredError("--out");
    if (o->json && !o->out.empty())
      throw CLI::ValidationError("--json", "prints the fidelity table alone, without --out");
    std::vector<fidelity::Result> closed_forms;
    if (o->out.empty()) {  // --fidelity alone: the table, no flight
      // The cases build their own scenes: an option of the flight would be silently ignored.
      for (const CLI::Option* opt : cmd->get_options())
        if (opt->count() > 0 && opt != fid && opt != json)
          throw CLI::ValidationError(opt->get_name(), "an option of the flight, and --fidelity without --out flies none");
      closed_forms = run_fidelity();
      if (o->json)
        std::cout << fidelity_json(closed_forms).dump(2) << "\n";
      else
        print_fidelity(std::cout, closed_forms);
      if (!all_pass(closed_forms)) exit_code = kFailure;
      return;
    }
    o->scene.estimate_for = "";  // both backends at once
    const SceneSpec spec = load_scene(o->scene);
    limit_memory(o->scene);  // after the up-front refusal: a later allocation fails with one line
    step_count(o->seconds, spec);  // refuses a run of absurdly many steps
    const std::filesystem::path dir(o->out);
    OutputDirectory out_dir(dir);
    const std::filesystem::path csv_path = dir / "compare.csv";
    PendingStream csv_file(csv_path);  // each file renamed into place once complete
    std::ostream& csv = csv_file.out();
    csv << std::setprecision(9);
    write_csv_header(csv);

    if (o->fidelity) {
      closed_forms = run_fidelity();
      if (!all_pass(closed_forms)) exit_code = kFailure;
    }
    const ScriptedControls script(o->seconds, spec.dt, spec.thrust);
    std::vector<Run> runs;
    std::vector<std::string> names = backend_names();
    if (o->with_plain)
      for (const std::string& ref : reference_backend_names()) names.push_back(ref);
    for (const auto& n : names) runs.push_back(Run{n, std::make_unique<Simulation>(spec, n), {}, 0.0});

    for (long i = 0; i < script.steps(); ++i) {
      bool any = false;
      for (Run& r : runs) {
        Simulation& sim = *r.sim;
        if (sim.diverged()) continue;
        any = true;
        const Controls c = script.at(i, sim.stats().balloons_attached);
        sim.set_thrust(c.thrust);
        if (c.release_balloons > 0) sim.release_balloons(c.release_balloons);
        sim.step();
        const StepStats s = sim.stats();
        r.wall_s += s.step_ms / 1000.0;
        Row row{i, sim.time(), ScriptedControls::phase_name(script.phase(i)), sim.snapshot().house_position,
                sim.snapshot().house_velocity, s};
        write_csv_row(csv, r.name, row);
        r.rows.push_back(std::move(row));
      }
      if (!any) break;
    }
    csv_file.commit();

    PendingFile png(dir / "compare.png");
    std::string plot_note = plot(*o, csv_path, png.temp_path(), spec.name);
    if (std::filesystem::exists(png.temp_path()))
      if (const std::string why = png.commit(); !why.empty())
        plot_note = "Plot not written (" + png.path().string() + ": " + why + ").";
    PendingStream md(dir / "summary.md");
    write_summary(md.out(), spec, script, o->seconds, runs, plot_note, o->fidelity ? &closed_forms : nullptr);
    md.commit();
    out_dir.keep();

    std::cout << "lahaut compare: scene " << spec.name << ", " << spec.balloons.count << " balloons, " << o->seconds
              << " s\n";
    for (const Run& r : runs) {
      const StepStats s = r.rows.empty() ? StepStats{} : r.rows.back().s;
      std::cout << "  " << std::setw(12) << std::left << r.name << std::right << " median " << std::fixed
                << std::setprecision(2) << median(ms_of(r)) << " ms/step, max stretch "
                << std::setprecision(3)
                << 100.0 * max_of(r, [](const Row& x) { return x.s.max_string_stretch; }) << " %, max overlap "
                << 100.0 * max_of(r, [](const Row& x) { return x.s.max_penetration_ratio; }) << " % r"
                << (s.diverged ? "  DIVERGED: " + s.divergence : "") << "\n";
      if (s.diverged) exit_code = kDiverged;
    }
    if (o->fidelity) print_fidelity(std::cout, closed_forms);  // and in summary.md
    std::cout << "  wrote " << csv_path.string() << ", " << (dir / "summary.md").string() << "; " << plot_note
              << "\n";
  });
}

}  // namespace lahaut::cli
