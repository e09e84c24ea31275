#include "backend/service/report.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>

#include "backend/service/html_report.h"
#include "backend/service/plot.h"
#include "forcecell/version.h"
#include "station/errors.h"

namespace fc {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kAxis[6] = {"x", "y", "z", "rx", "ry", "rz"};

void WriteText(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << text;
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);  // atomic: a reader never sees a half-written report
}

json PoseJson(const Isometry3& X) {
  const Quaternion q(X.linear());
  return {{"xyz_m", {X.translation().x(), X.translation().y(), X.translation().z()}},
          {"quat_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

std::string Num(double v) {
  if (std::isnan(v)) return "";
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

// The fields every report starts with.
json ReportHeader(const Project& project) {
  return {{"project", project.name}, {"software", {{"name", "forcecell"}, {"version", kVersion}}}};
}

std::string Fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// The force or torque along a state's search output, named as transition reasons name it.
std::string SearchSignal(const StepRecord& s) {
  if (s.search_output < 0 || s.search_output >= 6) return "";
  return std::string(s.search_output < 3 ? "F_" : "M_") + kAxis[s.search_output];
}

// Arms and runs get fixed colours in order of appearance; red and green stay free for
// outcomes where a plot shows them.
constexpr uint32_t kArmColors[] = {0x1f77b4, 0xff7f0e, 0x9467bd, 0x8c564b, 0x17becf, 0x7f7f7f};
constexpr uint32_t kRunColors[] = {0x1f77b4, 0xd62728, 0x2ca02c, 0x9467bd, 0xff7f0e, 0x8c564b};

}  // namespace

std::string SignalsCsv(const RunResult& run) {
  std::ostringstream s;
  const size_t n = run.joint_names.size();
  s << "t_s,step,state";
  for (size_t j = 0; j < n; ++j) s << ",q" << j + 1 << "_rad";
  for (size_t j = 0; j < n; ++j) s << ",qd" << j + 1 << "_rad_s";
  for (size_t j = 0; j < n; ++j) s << ",tau_ref" << j + 1 << "_Nm";
  s << ",Fx_N,Fy_N,Fz_N,Tx_Nm,Ty_Nm,Tz_Nm,Fx_W_N,Fy_W_N,Fz_W_N";
  for (int i = 0; i < 6; ++i) s << ",y_" << kAxis[i];
  for (int i = 0; i < 6; ++i) s << ",yd_" << kAxis[i];
  for (int i = 0; i < 6; ++i) s << ",Fy_" << kAxis[i];
  for (int i = 0; i < 6; ++i) s << ",ydd0_" << kAxis[i];
  for (int i = 0; i < 6; ++i) s << ",ctrl_" << kAxis[i];
  for (int i = 0; i < 6; ++i) s << ",ref_" << kAxis[i];
  s << ",F_contact_true_N\n";  // simulator truth: the largest contact force in the cell
  for (const RunSample& r : run.samples) {
    s << Num(r.t) << "," << r.step << ","
      << (r.step >= 0 ? run.steps[r.step].name : std::string("start"));
    for (size_t j = 0; j < n; ++j) s << "," << Num(r.q[j]);
    for (size_t j = 0; j < n; ++j) s << "," << Num(r.qd[j]);
    for (size_t j = 0; j < n; ++j) s << "," << Num(r.tau_ref[j]);
    for (int i = 0; i < 6; ++i) s << "," << Num(r.F_S_S[i]);
    for (int i = 0; i < 3; ++i) s << "," << Num(r.f_W[i]);
    for (int i = 0; i < 6; ++i) s << "," << Num(r.y[i]);
    for (int i = 0; i < 6; ++i) s << "," << Num(r.yd[i]);
    for (int i = 0; i < 6; ++i) s << "," << Num(r.F_y[i]);
    for (int i = 0; i < 6; ++i) s << "," << Num(r.yd_d0[i]);
    for (int i = 0; i < 6; ++i) s << "," << r.ctrl[i];
    for (int i = 0; i < 6; ++i) s << "," << Num(r.ref[i]);
    s << "," << Num(r.true_contact_force) << "\n";
  }
  return s.str();
}

ReportFiles WriteRunReport(const Project& project, const RunResult& run, const std::string& dir) {
  fs::create_directories(dir);
  ReportFiles files;
  files.json = (fs::path(dir) / "report.json").string();
  files.csv = (fs::path(dir) / "signals.csv").string();
  files.png = (fs::path(dir) / "forces.png").string();
  files.states_png = (fs::path(dir) / "states.png").string();
  files.html = (fs::path(dir) / "report.html").string();

  json j = ReportHeader(project);
  j["seed"] = run.seed;
  j["success"] = run.success;
  j["outcome"] = run.outcome;
  j["cycle_time_s"] = run.cycle_time_s;
  j["peak_contact_force_N"] = run.peak_contact_force;
  j["peak_true_contact_force_N"] = run.peak_true_contact_force;
  j["phantom_box_contacts_dropped"] = run.phantom_contacts_dropped;
  if (!run.grasp_estimates.empty()) {
    json segs = json::array();
    for (const GraspEstimateSegment& g : GraspEstimateSegments(run))
      segs.push_back({{"t_start_s", g.t0},
                      {"t_end_s", g.t1},
                      {"initial_error_mm", {g.initial_error[0] * 1e3, g.initial_error[1] * 1e3}},
                      {"final_error_mm", {g.final_error[0] * 1e3, g.final_error[1] * 1e3}},
                      {"time_to_2mm_s", g.time_to_2mm},
                      {"converged_after_s", g.converged_at}});
    j["grasp_estimation"] = segs;
  }
  j["logged_arm"] = run.logged_arm;
  j["logged_sensor"] = run.logged_sensor;
  json states = json::array();
  for (size_t i = 0; i < run.steps.size(); ++i) {
    const StepRecord& s = run.steps[i];
    json e = {{"index", i},
              {"name", s.name},
              {"kind", s.kind},
              {"arm", s.arm},
              {"start_s", s.t_start},
              {"end_s", s.t_end},
              {"duration_s", s.t_end - s.t_start},
              {"fired_by", s.fired_by},
              {"ok", !StepFailed(run, i)}};
    if (s.kind == "skill") {
      e["skill"] = s.skill;
      e["signal"] = SearchSignal(s);
      e["threshold"] = s.threshold;
      e["signal_value"] = std::isfinite(s.signal) ? json(s.signal) : json(nullptr);
    }
    states.push_back(e);
  }
  j["states"] = states;
  // thesis Table 3.1: each skill (native steps on their own), its time, which arm
  json skills = json::array();
  for (const SkillTiming& t : SkillTimings(run))
    skills.push_back({{"name", t.name},
                      {"kind", t.kind},
                      {"arm", t.arm},
                      {"start_s", t.t_start},
                      {"end_s", t.t_end},
                      {"duration_s", t.duration},
                      {"states", t.states},
                      {"first_step", t.first_step},
                      {"ok", t.ok},
                      {"outcome", t.outcome}});
  j["skills"] = skills;
  json tasks = json::array();
  for (const TaskTiming& t : TaskTimings(run)) {
    json e = {{"name", t.name},
              {"arms", t.arms},
              {"start_s", t.t_start},
              {"end_s", t.t_end},
              {"duration_s", t.duration},
              {"steps", t.steps},
              {"ok", t.ok}};
    if (const auto ref = TaskReference(project, t.name)) e["reference_s"] = *ref;
    tasks.push_back(e);
  }
  j["tasks"] = tasks;
  json arms = json::array();
  for (const ArmTiming& a : ArmTimings(run))
    arms.push_back({{"arm", a.arm},
                    {"start_s", a.t_start},
                    {"end_s", a.t_end},
                    {"busy_s", a.busy},
                    {"steps", a.steps}});
  j["arms"] = arms;
  json crit = json::array();
  for (const CriterionResult& c : run.criteria)
    crit.push_back({{"part_frame", c.part_frame},
                    {"target_frame", c.target_frame},
                    {"position_error_m", c.position_error},
                    {"rotation_error_rad", c.rotation_error},
                    {"tolerance_m", c.tolerance},
                    {"ok", c.ok}});
  j["criteria"] = crit;
  json parts = json::object();
  for (const auto& [name, X] : run.initial_part_poses) parts[name] = PoseJson(X);
  j["initial_part_poses"] = parts;
  json final_parts = json::object();
  for (const auto& [name, X] : run.final_part_poses) final_parts[name] = PoseJson(X);
  j["final_part_poses"] = final_parts;
  if (!run.final_threads.empty()) {
    nlohmann::json threads = nlohmann::json::object();
    for (const auto& [name, t] : run.final_threads)
      threads[name] = {{"engaged", t.engaged},
                       {"depth_m", t.depth},
                       {"turns", t.turns},
                       {"clamp_force_N", t.clamp_force},
                       {"grip_slips", t.grip_slips}};
    j["final_threads"] = threads;
  }
  j["files"] = {"report.json", "signals.csv", "forces.png", "states.png", "report.html"};
  WriteText(files.json, j.dump(2) + "\n");
  WriteText(files.csv, SignalsCsv(run));

  // forces.png: measured F/T force components, states shaded, thresholds dashed.
  PlotSpec spec;
  spec.title = project.name + " - seed " + std::to_string(run.seed) + " - " +
               (run.success ? "succeeded" : run.outcome) + " - cycle " +
               Num(std::round(run.cycle_time_s * 100) / 100) + " s";
  const uint32_t colors[3] = {0xd62728, 0x2ca02c, 0x1f77b4};
  // Three x/y/z curves of one signal; non-finite samples (outside skills) leave gaps.
  auto xyz = [&](PlotPanel* panel, const std::string& prefix, double scale, auto value) {
    for (int c = 0; c < 3; ++c) {
      PlotSeries s;
      s.label = prefix + kAxis[c];
      s.rgb = colors[c];
      for (const RunSample& r : run.samples) {
        s.t.push_back(r.t);
        s.v.push_back(scale * value(r, c));
      }
      panel->series.push_back(std::move(s));
    }
  };
  // The forces the thresholds apply to: along the skill's outputs, in its motion frame.
  PlotPanel forces;
  forces.y_label = "F along skill outputs [N]";
  xyz(&forces, "F_", 1.0, [](const RunSample& r, int c) { return r.F_y[c]; });
  PlotPanel ft;
  ft.y_label = "F/T " + run.logged_sensor + ", world [N]";
  xyz(&ft, "F_", 1.0, [](const RunSample& r, int c) { return r.f_W[c]; });
  PlotPanel pos;
  pos.y_label = "feature coords [mm]";
  xyz(&pos, "", 1000.0, [](const RunSample& r, int c) { return r.y[c]; });
  for (const StepRecord& s : run.steps) {
    PlotBand b;
    b.label = s.name;
    b.t0 = s.t_start;
    b.t1 = s.t_end;
    spec.bands.push_back(b);
    // threshold 0: the state has no force threshold (it ends by travel, time, ...)
    if (s.kind == "skill" && s.search_output >= 0 && s.search_output < 3 && s.threshold != 0.0) {
      PlotThreshold th;
      th.label = s.name + ": F_" + std::string(kAxis[s.search_output]) + " " +
                 (s.threshold > 0 ? ">= " : "<= ") + Num(s.threshold) + " N";
      th.value = s.threshold;
      th.t0 = s.t_start;
      th.t1 = s.t_end;
      th.rgb = colors[s.search_output];
      forces.thresholds.push_back(th);
    }
  }
  spec.panels.push_back(std::move(forces));
  spec.panels.push_back(std::move(ft));
  spec.panels.push_back(std::move(pos));
  RenderPlotPng(spec, files.png);
  // the failure reason is written beside its step in this plot
  WriteStatesPng(run, files.states_png,
                 project.name + " - seed " + std::to_string(run.seed) + " - " +
                     (run.success ? "succeeded" : "failed") + " - cycle " +
                     Fixed(run.cycle_time_s, 2) + " s");
  std::vector<HtmlImage> images = {
      {"Forces against time: the states shaded, each guarded motion's threshold dashed.",
       files.png},
      {"State sequence: one row per step, a skill's states under its heading, bars coloured "
       "by arm.",
       files.states_png}};
  if (!run.grasp_estimates.empty()) {
    files.grasp_png = (fs::path(dir) / "grasp.png").string();
    WriteGraspEstimatePng(run, files.grasp_png,
                          project.name + " - seed " + std::to_string(run.seed) +
                              " - grasp-offset estimation (Kalman filter, thesis 4.3)");
    images.push_back({"Grasp-offset estimation (thesis Fig. 4.4): forces and force-controller "
                      "velocities along y and z; y_u and z_u as estimated (blue), as used for "
                      "control (green: the guess until the filter converged) and the truth "
                      "(grey).",
                      files.grasp_png});
  }
  WriteText(files.html, RunReportHtml(project, run, images));
  return files;
}

std::vector<GraspEstimateSegment> GraspEstimateSegments(const RunResult& run) {
  std::vector<GraspEstimateSegment> out;
  const auto& g = run.grasp_estimates;
  for (size_t i = 0; i < g.size();) {
    size_t j = i + 1;
    while (j < g.size() && g[j].t - g[j - 1].t < 0.02) ++j;  // one state: consecutive samples
    GraspEstimateSegment seg;
    seg.t0 = g[i].t;
    seg.t1 = g[j - 1].t;
    seg.initial_error = g[i].s_control - g[i].s_true;
    seg.final_error = g[j - 1].s_hat - g[j - 1].s_true;
    // the guess is s_control before convergence; the filter starts from it
    double last_bad = seg.t0;
    for (size_t k = i; k < j; ++k) {
      if ((g[k].s_hat - g[k].s_true).cwiseAbs().maxCoeff() >= 0.002) last_bad = g[k].t;
      if (g[k].converged && seg.converged_at < 0) seg.converged_at = g[k].t - seg.t0;
    }
    if (seg.final_error.allFinite() && seg.final_error.cwiseAbs().maxCoeff() < 0.002)
      seg.time_to_2mm = last_bad - seg.t0;
    out.push_back(seg);
    i = j;
  }
  return out;
}

void WriteGraspEstimatePng(const RunResult& run, const std::string& png_path,
                           const std::string& title) {
  PlotSpec spec;
  spec.title = title;
  spec.height = 1100;
  const auto segs = GraspEstimateSegments(run);
  auto in_segment = [&](double t) {
    for (const GraspEstimateSegment& s : segs)
      if (t >= s.t0 - 0.3 && t <= s.t1 + 0.05) return true;
    return false;
  };
  PlotPanel forces{"force [N]", {}, {}}, vel{"force-controller velocity [mm/s]", {}, {}};
  PlotSeries Fy{"F_y", {}, {}, 0x2ca02c}, Fz{"F_z", {}, {}, 0x1f77b4};
  PlotSeries Fy_ref{"F_y ref", {}, {}, 0x98df8a}, Fz_ref{"F_z ref", {}, {}, 0xaec7e8};
  PlotSeries vy{"ydot_y", {}, {}, 0x2ca02c}, vz{"ydot_z", {}, {}, 0x1f77b4};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const RunSample& r : run.samples) {
    const bool on = in_segment(r.t);
    auto push = [&](PlotSeries& p, double v) {
      p.t.push_back(r.t);
      p.v.push_back(on ? v : nan);
    };
    push(Fy, r.F_y[1]);
    push(Fz, r.F_y[2]);
    push(Fy_ref, r.ctrl[1] == 'F' ? r.ref[1] : nan);
    push(Fz_ref, r.ctrl[2] == 'F' ? r.ref[2] : nan);
    push(vy, r.yd[1] * 1000.0);
    push(vz, r.yd[2] * 1000.0);
  }
  forces.series = {Fy_ref, Fz_ref, Fy, Fz};
  vel.series = {vy, vz};
  PlotPanel yu{"y_u [mm]", {}, {}}, zu{"z_u [mm]", {}, {}};
  for (int k = 0; k < 2; ++k) {
    PlotPanel& p = k == 0 ? yu : zu;
    PlotSeries hat{"estimate", {}, {}, 0x1f77b4}, ctl{"used for control", {}, {}, 0x2ca02c},
        truth{"truth", {}, {}, 0x7f7f7f};
    double t_prev = -1.0;
    for (const GraspEstimateSample& g : run.grasp_estimates) {
      if (t_prev >= 0 && g.t - t_prev > 0.02)  // a gap between two estimating states
        for (PlotSeries* s : {&hat, &ctl, &truth}) {
          s->t.push_back(0.5 * (g.t + t_prev));
          s->v.push_back(nan);
        }
      t_prev = g.t;
      hat.t.push_back(g.t);
      hat.v.push_back(g.s_hat[k] * 1000.0);
      ctl.t.push_back(g.t);
      ctl.v.push_back(g.s_control[k] * 1000.0);
      truth.t.push_back(g.t);
      truth.v.push_back(g.s_true[k] * 1000.0);
    }
    p.series = {truth, ctl, hat};
  }
  spec.panels = {forces, vel, yu, zu};
  for (const StepRecord& s : run.steps)
    if (s.kind == "skill" && in_segment(s.t_start + 1e-3))
      spec.bands.push_back({s.name, s.t_start, s.t_end});
  RenderPlotPng(spec, png_path);
}

bool StepFailed(const RunResult& run, size_t index) {
  FC_DEMAND(index < run.steps.size());
  const StepRecord& s = run.steps[index];
  if (s.fired_by == "aborted") return true;
  if (s.kind != "skill") return s.fired_by != "done";
  // a skill state's failed check (timeout, force limit) is the reason the run gives
  if (run.success || s.fired_by.empty()) return false;
  const std::string& o = run.outcome;
  return o.size() >= s.fired_by.size() &&
         o.compare(o.size() - s.fired_by.size(), s.fired_by.size(), s.fired_by) == 0;
}

namespace {

// The timing rows and, for each, the indices of its steps.
std::vector<SkillTiming> TimingRows(const RunResult& run,
                                    std::vector<std::vector<size_t>>* members) {
  std::vector<SkillTiming> rows;
  members->clear();
  std::map<std::string, size_t> last_row;  // per arm
  for (size_t i = 0; i < run.steps.size(); ++i) {
    const StepRecord& s = run.steps[i];
    const bool skill = s.kind == "skill";
    size_t r = rows.size();
    if (skill) {
      const auto it = last_row.find(s.arm);
      if (it != last_row.end() && rows[it->second].kind == "skill" &&
          rows[it->second].name == s.skill)
        r = it->second;
    }
    if (r == rows.size()) {
      SkillTiming t;
      t.name = skill ? s.skill : s.name;
      t.kind = skill ? "skill" : "native";
      t.arm = s.arm;
      t.t_start = s.t_start;
      t.t_end = s.t_end;
      t.first_step = static_cast<int>(i);
      t.outcome = "done";
      rows.push_back(t);
      members->emplace_back();
    }
    SkillTiming& t = rows[r];
    t.t_start = std::min(t.t_start, s.t_start);
    t.t_end = std::max(t.t_end, s.t_end);
    t.duration = t.t_end - t.t_start;
    ++t.states;
    (*members)[r].push_back(i);
    if (t.ok && StepFailed(run, i)) {
      t.ok = false;
      t.outcome = skill ? s.name + ": " + s.fired_by : s.fired_by;
    }
    last_row[s.arm] = r;
  }
  return rows;
}

}  // namespace

std::vector<SkillTiming> SkillTimings(const RunResult& run) {
  std::vector<std::vector<size_t>> members;
  return TimingRows(run, &members);
}

std::optional<double> TaskReference(const Project& project, const std::string& task) {
  const auto it = project.task_reference_s.find(task);
  if (it == project.task_reference_s.end()) return std::nullopt;
  return it->second;
}

std::vector<TaskTiming> TaskTimings(const RunResult& run) {
  std::vector<TaskTiming> rows;
  std::map<std::string, size_t> row_of;  // task name -> row
  for (size_t i = 0; i < run.steps.size(); ++i) {
    const StepRecord& s = run.steps[i];
    if (s.task.empty()) continue;
    auto it = row_of.find(s.task);
    if (it == row_of.end()) {
      TaskTiming t;
      t.name = s.task;
      t.t_start = s.t_start;
      t.t_end = s.t_end;
      it = row_of.emplace(s.task, rows.size()).first;
      rows.push_back(t);
    }
    TaskTiming& t = rows[it->second];
    t.t_start = std::min(t.t_start, s.t_start);
    t.t_end = std::max(t.t_end, s.t_end);
    t.duration = t.t_end - t.t_start;
    ++t.steps;
    // a two-arm skill's steps name both arms ("yumi/right+yumi/left")
    std::istringstream arms(s.arm);
    std::string a;
    while (std::getline(arms, a, '+'))
      if (!a.empty() && std::find(t.arms.begin(), t.arms.end(), a) == t.arms.end()) t.arms.push_back(a);
    if (StepFailed(run, i)) t.ok = false;
  }
  return rows;
}

std::vector<ArmTiming> ArmTimings(const RunResult& run) {
  std::vector<ArmTiming> arms;
  for (const StepRecord& s : run.steps) {
    if (s.arm.empty()) continue;  // a wait belongs to no arm
    auto it =
        std::find_if(arms.begin(), arms.end(), [&](const ArmTiming& a) { return a.arm == s.arm; });
    if (it == arms.end()) {
      ArmTiming a;
      a.arm = s.arm;
      a.t_start = s.t_start;
      a.t_end = s.t_end;
      arms.push_back(a);
      it = arms.end() - 1;
    }
    it->t_start = std::min(it->t_start, s.t_start);
    it->t_end = std::max(it->t_end, s.t_end);
    it->busy += s.t_end - s.t_start;
    ++it->steps;
  }
  return arms;
}

namespace {

// A row of a state plot: a native step, a skill execution's heading, or one of its states.
struct PlotRowKey {
  std::string skill;   // "" for a native step
  std::string name;    // the step's name; "" for a heading
  int occurrence = 0;  // the k-th native step of this name, or the k-th execution of the skill
  bool operator==(const PlotRowKey&) const = default;
};

struct PlotRows {
  std::vector<PlotRowKey> rows;
  std::vector<int> step_row;  // row of each step
  std::vector<int> timing;    // timing row (TimingRows) of each plot row
};

PlotRows MakePlotRows(const RunResult& run, const std::vector<SkillTiming>& timings,
                      const std::vector<std::vector<size_t>>& members, bool headings) {
  PlotRows out;
  out.step_row.assign(run.steps.size(), -1);
  std::map<std::pair<std::string, std::string>, int> seen;  // (skill, name) -> occurrences
  for (size_t t = 0; t < timings.size(); ++t) {
    const bool skill = timings[t].kind == "skill";
    const int occurrence = seen[{skill ? timings[t].name : "", skill ? "" : timings[t].name}]++;
    const size_t first = out.rows.size();
    if (skill && headings) {
      out.rows.push_back({timings[t].name, "", occurrence});
      out.timing.push_back(static_cast<int>(t));
    }
    for (size_t i : members[t]) {
      const PlotRowKey key{skill ? timings[t].name : "", run.steps[i].name, occurrence};
      const auto it = std::find(out.rows.begin() + static_cast<long>(first), out.rows.end(), key);
      out.step_row[i] = static_cast<int>(it - out.rows.begin());
      if (it == out.rows.end()) {
        out.rows.push_back(key);
        out.timing.push_back(static_cast<int>(t));
      }
    }
  }
  return out;
}

}  // namespace

StatePlotLayout WriteStatesPng(const RunResult& run, const std::string& png_path,
                               const std::string& title) {
  StatePlotSpec spec;
  spec.style = StatePlotSpec::Style::kBars;
  spec.title = title;
  std::vector<std::string> arms;
  auto trace_of = [&](const std::string& arm) {
    const auto it = std::find(arms.begin(), arms.end(), arm);
    if (it != arms.end()) return static_cast<size_t>(it - arms.begin());
    arms.push_back(arm);
    StateTrace tr;
    tr.label = arm.empty() ? "(no arm)" : arm;
    tr.rgb = kArmColors[(arms.size() - 1) % std::size(kArmColors)];
    spec.traces.push_back(tr);
    return arms.size() - 1;
  };
  std::vector<std::vector<size_t>> members;
  const std::vector<SkillTiming> timings = TimingRows(run, &members);
  const PlotRows rows = MakePlotRows(run, timings, members, true);
  for (size_t r = 0; r < rows.rows.size(); ++r) {
    const PlotRowKey& k = rows.rows[r];
    const SkillTiming& t = timings[rows.timing[r]];
    StateRow row;
    row.label = k.name.empty() ? "skill " + k.skill : k.name;
    row.heading = k.name.empty();
    row.group = k.skill.empty() ? -1 : rows.timing[r];
    spec.rows.push_back(row);
    if (row.heading) {
      StateInterval span;
      span.row = static_cast<int>(r);
      span.t0 = t.t_start;
      span.t1 = t.t_end;
      span.summary = true;
      span.note = Fixed(t.duration, 2) + " s";
      spec.traces[trace_of(t.arm)].intervals.push_back(span);
    }
  }
  // a row's visits: one note beside a single bar, a summary beside the last of several
  std::vector<std::vector<size_t>> visits(rows.rows.size());
  for (size_t i = 0; i < run.steps.size(); ++i) visits[rows.step_row[i]].push_back(i);
  for (size_t r = 0; r < visits.size(); ++r) {
    double total = 0.0;
    int failed = -1;
    for (size_t i : visits[r]) {
      total += run.steps[i].t_end - run.steps[i].t_start;
      if (failed < 0 && StepFailed(run, i)) failed = static_cast<int>(i);
    }
    for (size_t v = 0; v < visits[r].size(); ++v) {
      const StepRecord& s = run.steps[visits[r][v]];
      StateInterval iv;
      iv.row = static_cast<int>(r);
      iv.t0 = s.t_start;
      iv.t1 = s.t_end;
      if (v + 1 == visits[r].size()) {
        iv.alert = failed >= 0;
        const StepRecord& why = failed >= 0 ? run.steps[failed] : s;
        iv.note = visits[r].size() == 1
                      ? Fixed(s.t_end - s.t_start, 2) + " s"
                      : std::to_string(visits[r].size()) + " visits, " + Fixed(total, 2) + " s";
        if (iv.alert || (visits[r].size() == 1 && s.kind == "skill" && !s.fired_by.empty()))
          iv.note += "   " + why.fired_by;
      }
      spec.traces[trace_of(s.arm)].intervals.push_back(iv);
    }
  }
  TimeMarker end;
  end.t = run.cycle_time_s;
  end.label = (run.success ? "cycle " : "failed at ") + Fixed(run.cycle_time_s, 2) + " s";
  end.rgb = run.success ? 0x555555 : 0xb71c1c;
  spec.markers.push_back(end);
  return RenderStatePlotPng(spec, png_path);
}

StatePlotLayout WriteStateComparisonPng(const std::vector<RunResult>& runs,
                                        const std::vector<std::string>& labels,
                                        const std::string& png_path, const std::string& title) {
  FC_DEMAND(labels.size() == runs.size());
  // merge: a row missing so far goes right after the previous row of its run
  std::vector<PlotRowKey> rows;
  std::vector<PlotRows> run_rows;
  for (const RunResult& run : runs) {
    std::vector<std::vector<size_t>> members;
    const std::vector<SkillTiming> timings = TimingRows(run, &members);
    run_rows.push_back(MakePlotRows(run, timings, members, false));
    size_t next = 0;
    for (const PlotRowKey& k : run_rows.back().rows) {
      const auto it = std::find(rows.begin(), rows.end(), k);
      if (it != rows.end()) {
        next = static_cast<size_t>(it - rows.begin()) + 1;
      } else {
        rows.insert(rows.begin() + static_cast<long>(next), k);
        ++next;
      }
    }
  }
  StatePlotSpec spec;
  spec.style = StatePlotSpec::Style::kSteps;
  spec.title = title;
  int group = -1;
  for (size_t i = 0; i < rows.size(); ++i) {
    StateRow row;
    row.label = rows[i].name;
    if (!rows[i].skill.empty()) {
      if (i == 0 || rows[i - 1].skill != rows[i].skill ||
          rows[i - 1].occurrence != rows[i].occurrence)
        ++group;
      row.group = group;
    }
    spec.rows.push_back(row);
  }
  for (size_t r = 0; r < runs.size(); ++r) {
    const RunResult& run = runs[r];
    StateTrace tr;
    tr.rgb = kRunColors[r % std::size(kRunColors)];
    tr.label =
        labels[r] + ": " + (run.success ? "" : "failed at ") + Fixed(run.cycle_time_s, 2) + " s";
    for (size_t i = 0; i < run.steps.size(); ++i) {
      const PlotRowKey& k = run_rows[r].rows[run_rows[r].step_row[i]];
      StateInterval iv;
      iv.row = static_cast<int>(std::find(rows.begin(), rows.end(), k) - rows.begin());
      iv.t0 = run.steps[i].t_start;
      iv.t1 = run.steps[i].t_end;
      tr.intervals.push_back(iv);
    }
    spec.traces.push_back(tr);
    TimeMarker end;
    end.t = run.cycle_time_s;
    end.label = Fixed(run.cycle_time_s, 2) + " s";
    end.rgb = tr.rgb;
    spec.markers.push_back(end);
  }
  return RenderStatePlotPng(spec, png_path);
}

std::string FailureGroup(const std::string& outcome) {
  const std::string& s = outcome;
  const size_t n = s.size();
  auto digit = [&](size_t i) { return i < n && std::isdigit(static_cast<unsigned char>(s[i])); };
  auto word = [&](size_t i) {
    return i < n && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '_');
  };
  // a number starts after neither a word character nor a joiner ('-', '.', '+') that follows
  // one: the digits of "f1", "y-search2" or "v1.2" belong to a name
  auto may_start = [&](size_t i) {
    if (i == 0) return true;
    if (word(i - 1)) return false;
    const char c = s[i - 1];
    return !((c == '-' || c == '.' || c == '+') && i >= 2 && word(i - 2));
  };
  std::string out;
  size_t i = 0;
  while (i < n) {
    size_t k = i;
    if (s[k] == '-' || s[k] == '+') ++k;
    size_t digits = 0;
    for (; digit(k); ++k) ++digits;
    if (k < n && s[k] == '.' && digit(k + 1))
      for (++k; digit(k); ++k) ++digits;
    if (digits == 0 || !may_start(i) || (k < n && s[k] == '_')) {
      out += s[i++];
      continue;
    }
    if (k < n && (s[k] == 'e' || s[k] == 'E')) {  // exponent
      size_t e = k + 1;
      if (e < n && (s[e] == '-' || s[e] == '+')) ++e;
      if (digit(e)) {
        while (digit(e)) ++e;
        k = e;
      }
    }
    out += '#';
    i = k;
  }
  return out;
}

TrialsSummary SummarizeTrials(const std::vector<RunResult>& runs) {
  TrialsSummary s;
  s.trials = static_cast<int>(runs.size());
  std::map<std::string, FailureGroupStats> groups;
  std::map<std::string, size_t> task_row;
  for (const RunResult& r : runs) {
    if (r.success) {
      ++s.successes;
      s.cycle_times.push_back(r.cycle_time_s);
      for (const TaskTiming& t : TaskTimings(r)) {
        const auto [it, added] = task_row.emplace(t.name, s.tasks.size());
        if (added) s.tasks.push_back({t.name, 0, 0.0, t.duration, t.duration});
        TaskStats& ts = s.tasks[it->second];
        ++ts.runs;
        ts.mean += (t.duration - ts.mean) / ts.runs;
        ts.min = std::min(ts.min, t.duration);
        ts.max = std::max(ts.max, t.duration);
      }
    } else {
      FailureGroupStats& g = groups[FailureGroup(r.outcome)];
      if (g.count++ == 0) g.example = r.outcome;
      g.seeds.push_back(r.seed);
    }
    if (!r.criteria.empty()) s.seat_errors.push_back(r.criteria[0].position_error);
  }
  s.success_rate = s.trials ? static_cast<double>(s.successes) / s.trials : 0.0;
  if (!s.cycle_times.empty()) {
    std::vector<double> c = s.cycle_times;
    std::sort(c.begin(), c.end());
    s.cycle_min = c.front();
    s.cycle_max = c.back();
    s.cycle_median = c.size() % 2 ? c[c.size() / 2] : 0.5 * (c[c.size() / 2 - 1] + c[c.size() / 2]);
    s.cycle_mean = std::accumulate(c.begin(), c.end(), 0.0) / c.size();
    double v = 0.0;
    for (double x : c) v += (x - s.cycle_mean) * (x - s.cycle_mean);
    s.cycle_std = c.size() > 1 ? std::sqrt(v / (c.size() - 1)) : 0.0;
  }
  for (auto& [reason, g] : groups) {
    g.reason = reason;
    s.failure_reasons.push_back(std::move(g));
  }
  // the map gave them sorted by reason: ties keep that order
  std::stable_sort(
      s.failure_reasons.begin(), s.failure_reasons.end(),
      [](const FailureGroupStats& a, const FailureGroupStats& b) { return a.count > b.count; });
  return s;
}

TrialsReportFiles WriteTrialsReport(const Project& project, const std::vector<RunResult>& runs,
                                    const TrialsSummary& s, const std::string& dir,
                                    const std::vector<HtmlImage>& extra_images) {
  fs::create_directories(dir);
  TrialsReportFiles files;
  files.json = (fs::path(dir) / "report.json").string();
  files.png = (fs::path(dir) / "trials.png").string();
  files.html = (fs::path(dir) / "report.html").string();
  json j = ReportHeader(project);
  j["trials"] = s.trials;
  j["successes"] = s.successes;
  j["success_rate"] = s.success_rate;
  j["success"] = s.successes == s.trials;
  j["cycle_time_s"] = {{"mean", s.cycle_mean}, {"std", s.cycle_std}, {"min", s.cycle_min},
                       {"median", s.cycle_median}, {"max", s.cycle_max},
                       {"values", s.cycle_times}};
  json reasons = json::array();
  for (const FailureGroupStats& g : s.failure_reasons)
    reasons.push_back(
        {{"reason", g.reason}, {"count", g.count}, {"seeds", g.seeds}, {"example", g.example}});
  j["failure_reasons"] = reasons;
  json tasks = json::array();
  for (const TaskStats& t : s.tasks) {
    json e = {{"name", t.name}, {"runs", t.runs}, {"mean_s", t.mean}, {"min_s", t.min},
              {"max_s", t.max}};
    if (const auto ref = TaskReference(project, t.name)) e["reference_s"] = *ref;
    tasks.push_back(e);
  }
  j["tasks"] = tasks;
  json table = json::array();
  for (const RunResult& r : runs) {
    json e = {{"seed", r.seed},
              {"success", r.success},
              {"outcome", r.outcome},
              {"cycle_time_s", r.cycle_time_s},
              {"peak_contact_force_N", r.peak_contact_force},
              {"peak_true_contact_force_N", r.peak_true_contact_force},
              {"phantom_box_contacts_dropped", r.phantom_contacts_dropped}};
    if (!r.success) e["failure_group"] = FailureGroup(r.outcome);
    if (!r.criteria.empty()) e["seat_error_m"] = r.criteria[0].position_error;
    table.push_back(e);
  }
  j["runs"] = table;
  j["files"] = {"report.json", "trials.png", "report.html"};
  WriteText(files.json, j.dump(2) + "\n");

  PlotSpec spec;
  spec.title = project.name + " - " + std::to_string(s.successes) + "/" +
               std::to_string(s.trials) + " trials succeeded";
  spec.x_label = "trial (seed)";
  PlotPanel cyc;
  cyc.y_label = "cycle time [s]";
  PlotSeries ok, bad;
  ok.label = "succeeded";
  ok.rgb = 0x2ca02c;
  ok.markers = true;
  bad.label = "failed";
  bad.rgb = 0xd62728;
  bad.markers = true;
  PlotPanel seat;
  seat.y_label = "seat error [mm]";
  PlotSeries err;
  err.label = "part frame to target";
  err.rgb = 0x1f77b4;
  err.markers = true;
  for (const RunResult& r : runs) {
    (r.success ? ok : bad).t.push_back(static_cast<double>(r.seed));
    (r.success ? ok : bad).v.push_back(r.cycle_time_s);
    if (!r.criteria.empty()) {
      err.t.push_back(static_cast<double>(r.seed));
      err.v.push_back(r.criteria[0].position_error * 1000.0);
    }
  }
  for (PlotSeries* p : {&ok, &bad})
    if (!p->t.empty()) cyc.series.push_back(*p);
  spec.panels.push_back(cyc);
  if (!err.t.empty()) {
    seat.series.push_back(err);
    if (!runs.empty() && !runs[0].criteria.empty()) {
      PlotThreshold th;
      th.label = "tolerance";
      th.value = runs[0].criteria[0].tolerance * 1000.0;
      th.t0 = static_cast<double>(runs.front().seed);
      th.t1 = static_cast<double>(runs.back().seed);
      seat.thresholds.push_back(th);
    }
    spec.panels.push_back(seat);
  }
  RenderPlotPng(spec, files.png);
  WriteText(files.html,
            TrialsReportHtml(project, runs, s, [&] {
              std::vector<HtmlImage> images = {
                  {"Cycle time of each trial (failed ones in red) and the seat error against its "
                   "tolerance.",
                   files.png}};
              images.insert(images.end(), extra_images.begin(), extra_images.end());
              return images;
            }()));
  return files;
}

}  // namespace fc
