#include "backend/service/html_report.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "forcecell/version.h"

namespace fc {
namespace {

const char* const kAxis[6] = {"x", "y", "z", "rx", "ry", "rz"};

// Light page, tables with tabular figures, a coloured outcome banner; prints as it shows.
constexpr const char* kCss = R"css(
:root { color-scheme: light; }
body { margin: 0; background: #f4f5f7; color: #222;
       font: 15px/1.45 "DejaVu Sans", system-ui, sans-serif; }
main { max-width: 1460px; margin: 0 auto; padding: 18px 28px 40px; background: #fff; }
h1 { font-size: 26px; margin: 6px 0 4px; }
h2 { font-size: 19px; margin: 30px 0 10px; padding-bottom: 4px; border-bottom: 2px solid #dde3ea; }
p.desc { margin: 0 0 14px; color: #444; max-width: 70em; }
.banner { padding: 12px 16px; border-radius: 6px; font-size: 18px; margin: 10px 0 16px;
          border-left: 8px solid; }
.banner.ok { background: #e6f4e6; border-color: #2e8b32; color: #1d5e20; }
.banner.fail { background: #fbe7e6; border-color: #c62828; color: #8e1b1b; }
.banner.partial { background: #fff4e0; border-color: #e08a00; color: #7a4a00; }
.cards { display: flex; flex-wrap: wrap; gap: 10px; margin: 6px 0 8px; }
.card { border: 1px solid #dde3ea; border-radius: 6px; padding: 8px 14px; min-width: 150px;
        background: #fafbfc; }
.card .k { display: block; font-size: 12.5px; color: #5a6470; }
.card .v { display: block; font-size: 20px; font-variant-numeric: tabular-nums; }
figure { margin: 8px 0 18px; }
figure img { max-width: 100%; height: auto; border: 1px solid #dde3ea; }
figcaption { font-size: 13px; color: #555; margin-top: 4px; }
table { border-collapse: collapse; margin: 6px 0 12px; font-size: 14px; }
th, td { border: 1px solid #d5dbe2; padding: 4px 9px; text-align: left; vertical-align: top; }
thead th { background: #eef2f6; }
td.n, th.n { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
tr.skill td { background: #f3f6fa; font-weight: bold; }
tr.sub td.name { padding-left: 26px; }
tr.failed td { background: #fbe7e6; color: #8e1b1b; }
tfoot td { font-weight: bold; background: #eef2f6; }
td.why { font-family: "DejaVu Sans Mono", monospace; font-size: 13px; }
.muted { color: #6a737d; }
footer { margin-top: 34px; font-size: 13px; color: #6a737d; border-top: 1px solid #dde3ea;
         padding-top: 8px; }
)css";

std::string Fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path + "' for report.html");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Width and height from a PNG's IHDR chunk.
void PngSize(const std::string& png, const std::string& path, unsigned* w, unsigned* h) {
  static const char kSig[] = "\x89PNG\r\n\x1a\n";
  if (png.size() < 24 || png.compare(0, 8, kSig, 8) != 0 || png.compare(12, 4, "IHDR") != 0)
    throw std::runtime_error("'" + path + "' is not a PNG");
  auto be32 = [&](size_t at) {
    unsigned v = 0;
    for (size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(png[at + k]);
    return v;
  };
  *w = be32(16);
  *h = be32(20);
}

// Builds the page; every text argument is escaped here, markup is passed only as literals.
class Page {
 public:
  void Raw(const std::string& html) { out_ << html; }
  void Text(const std::string& text) { out_ << HtmlEscape(text); }
  // <tag class="cls">text</tag>
  void Element(const char* tag, const std::string& text, const char* cls = nullptr) {
    out_ << "<" << tag;
    if (cls) out_ << " class=\"" << cls << "\"";
    out_ << ">" << HtmlEscape(text) << "</" << tag << ">";
  }
  void Cell(const std::string& text, const char* cls = nullptr) { Element("td", text, cls); }
  void HeaderRow(std::initializer_list<std::pair<const char*, bool>> cols) {
    out_ << "<thead><tr>";
    for (const auto& [name, numeric] : cols) Element("th", name, numeric ? "n" : nullptr);
    out_ << "</tr></thead>\n";
  }
  void HeaderRow(const std::vector<std::pair<std::string, bool>>& cols) {
    out_ << "<thead><tr>";
    for (const auto& [name, numeric] : cols) Element("th", name, numeric ? "n" : nullptr);
    out_ << "</tr></thead>\n";
  }
  void Card(const std::string& key, const std::string& value) {
    out_ << "<div class=\"card\">";
    Element("span", key, "k");
    Element("span", value, "v");
    out_ << "</div>";
  }
  void Image(const HtmlImage& im) {
    const std::string png = ReadFile(im.png_path);
    unsigned w = 0, h = 0;
    PngSize(png, im.png_path, &w, &h);
    out_ << "<figure><img alt=\"" << HtmlEscape(im.caption) << "\" width=\"" << w << "\" height=\""
         << h << "\" src=\"data:image/png;base64," << Base64Encode(png) << "\">";
    Element("figcaption", im.caption);
    out_ << "</figure>\n";
  }
  void Begin(const std::string& title) {
    out_ << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
    Element("title", title);
    out_ << "\n<style>" << kCss << "</style>\n</head>\n<body>\n<main>\n";
  }
  void End() {
    out_ << "<footer>";
    Text(std::string("forcecell ") + kVersion);
    out_ << "</footer>\n</main>\n</body>\n</html>\n";
  }
  std::string str() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

void Header(Page* p, const Project& project) {
  p->Element("h1", project.name);
  if (!project.description.empty()) p->Element("p", project.description, "desc");
  p->Raw("\n");
}

// The force (or torque) along a skill state's search output, named as its transition
// reasons name it: "F_z", "M_rx".
std::string SearchForce(const StepRecord& s) {
  if (s.kind != "skill" || s.search_output < 0 || s.search_output >= 6) return "";
  return std::string(s.search_output < 3 ? "F_" : "M_") + kAxis[s.search_output];
}

// The step's signal and threshold belong together only when the state ended by the force
// threshold on its search output (a record keeps one threshold; a state may end by a
// travel, a time or another output's force): "" otherwise.
std::string ThresholdSignal(const StepRecord& s) {
  const std::string f = SearchForce(s);
  if (f.empty() || s.threshold == 0.0 || s.fired_by.rfind(f + " ", 0) != 0) return "";
  return f;
}

std::string SignalUnit(const StepRecord& s) { return s.search_output >= 3 ? " Nm" : " N"; }

// A task row's reference time cell (<task reference_s>), empty when the task has none.
void ReferenceCell(Page* p, const Project& project, const std::string& task) {
  const auto ref = TaskReference(project, task);
  p->Cell(ref ? Fixed(*ref, 1) : "", "n");
}

}  // namespace

std::string HtmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string Base64Encode(const std::string& bytes) {
  static const char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t v = static_cast<unsigned char>(bytes[i]) << 16 |
                       static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kDigits[v >> 18];
    out += kDigits[(v >> 12) & 63];
    out += kDigits[(v >> 6) & 63];
    out += kDigits[v & 63];
  }
  if (i < bytes.size()) {
    uint32_t v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kDigits[v >> 18];
    out += kDigits[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string RunReportHtml(const Project& project, const RunResult& run,
                          const std::vector<HtmlImage>& images) {
  Page p;
  p.Begin(project.name + " - seed " + std::to_string(run.seed) + " - " +
          (run.success ? "succeeded" : "failed"));
  Header(&p, project);
  if (run.success) {
    p.Element("div", "Succeeded", "banner ok");
  } else {
    p.Raw("<div class=\"banner fail\"><b>Failed:</b> ");
    p.Text(run.outcome);
    p.Raw("</div>");
  }
  p.Raw("\n<div class=\"cards\">");
  p.Card("cycle time", Fixed(run.cycle_time_s, 3) + " s");
  p.Card("peak F/T force" + (run.logged_sensor.empty() ? "" : " (" + run.logged_sensor + ")"),
         Fixed(run.peak_contact_force, 2) + " N");
  p.Card("peak contact force (simulator truth)", Fixed(run.peak_true_contact_force, 2) + " N");
  // Only when the collider guard struck (box_box_guard.h): where to look if the run surprises.
  if (run.phantom_contacts_dropped > 0)
    p.Card("phantom box-box contacts dropped (MuJoCo 2.2 collider guard)",
           std::to_string(run.phantom_contacts_dropped));
  if (!run.criteria.empty()) {
    const CriterionResult& c = run.criteria[0];
    p.Card("seat error (" + c.part_frame + ")", Fixed(c.position_error * 1000.0, 3) + " mm of " +
                                                    Fixed(c.tolerance * 1000.0, 2) + " mm");
  }
  p.Card("seed", std::to_string(run.seed));
  p.Card("steps", std::to_string(run.steps.size()));
  p.Raw("</div>\n");

  for (const HtmlImage& im : images) p.Image(im);

  // thesis Table 3.1: the program's tasks, their times and arms
  const std::vector<TaskTiming> tasks = TaskTimings(run);
  if (!tasks.empty()) {
    std::vector<std::string> arm_names;  // single arms (a two-arm skill's steps name both)
    for (const TaskTiming& t : tasks)
      for (const std::string& a : t.arms)
        if (std::find(arm_names.begin(), arm_names.end(), a) == arm_names.end()) arm_names.push_back(a);
    std::sort(arm_names.begin(), arm_names.end(), std::greater<>());  // right before left
    p.Raw("<h2>Tasks</h2>\n<table>\n");
    // the project's reference times (e.g. thesis Table 3.1) beside the measured ones
    const bool refs = !project.task_reference_s.empty();
    std::vector<std::pair<std::string, bool>> head = {{"task", false}, {"time [s]", true}};
    if (refs) head.push_back({"reference [s]", true});
    head.push_back({"start [s]", true});
    head.push_back({"end [s]", true});
    for (const std::string& a : arm_names) head.push_back({a, false});
    p.HeaderRow(head);
    p.Raw("<tbody>\n");
    for (const TaskTiming& t : tasks) {
      p.Raw(t.ok ? "<tr>" : "<tr class=\"failed\">");
      p.Cell(t.name);
      p.Cell(Fixed(t.duration, 2), "n");
      if (refs) ReferenceCell(&p, project, t.name);
      p.Cell(Fixed(t.t_start, 2), "n");
      p.Cell(Fixed(t.t_end, 2), "n");
      for (const std::string& a : arm_names)
        p.Cell(std::find(t.arms.begin(), t.arms.end(), a) != t.arms.end() ? "X" : "-");
      p.Raw("</tr>\n");
    }
    p.Raw("</tbody>\n</table>\n");
  }

  // every native step and skill, its time and arm
  const std::vector<SkillTiming> timings = SkillTimings(run);
  p.Raw("<h2>Timing</h2>\n<table>\n");
  p.HeaderRow({{"skill / step", false},
               {"arm", false},
               {"start [s]", true},
               {"end [s]", true},
               {"duration [s]", true},
               {"states", true},
               {"outcome", false}});
  p.Raw("<tbody>\n");
  for (const SkillTiming& t : timings) {
    p.Raw(!t.ok ? "<tr class=\"failed\">" : t.kind == "skill" ? "<tr class=\"skill\">" : "<tr>");
    p.Cell(t.kind == "skill" ? "skill " + t.name : t.name);
    p.Cell(t.arm);
    p.Cell(Fixed(t.t_start, 3), "n");
    p.Cell(Fixed(t.t_end, 3), "n");
    p.Cell(Fixed(t.duration, 3), "n");
    p.Cell(std::to_string(t.states), "n");
    p.Cell(t.outcome, "why");
    p.Raw("</tr>\n");
  }
  p.Raw("</tbody>\n<tfoot><tr>");
  p.Cell("cycle time");
  p.Cell("");
  p.Cell(Fixed(0.0, 3), "n");
  p.Cell(Fixed(run.cycle_time_s, 3), "n");
  p.Cell(Fixed(run.cycle_time_s, 3), "n");
  p.Cell(std::to_string(run.steps.size()), "n");
  p.Cell(run.success ? "succeeded" : "failed");
  p.Raw("</tr></tfoot>\n</table>\n");

  const std::vector<ArmTiming> arms = ArmTimings(run);
  p.Raw("<table>\n");
  p.HeaderRow({{"arm", false},
               {"steps", true},
               {"first start [s]", true},
               {"last end [s]", true},
               {"busy [s]", true},
               {"busy share of the cycle", true}});
  p.Raw("<tbody>\n");
  for (const ArmTiming& a : arms) {
    p.Raw("<tr>");
    p.Cell(a.arm);
    p.Cell(std::to_string(a.steps), "n");
    p.Cell(Fixed(a.t_start, 3), "n");
    p.Cell(Fixed(a.t_end, 3), "n");
    p.Cell(Fixed(a.busy, 3), "n");
    p.Cell(run.cycle_time_s > 0 ? Fixed(100.0 * a.busy / run.cycle_time_s, 1) + " %" : "", "n");
    p.Raw("</tr>\n");
  }
  p.Raw("</tbody>\n</table>\n");

  // every step and why it ended
  p.Raw("<h2>Steps</h2>\n<table>\n");
  p.HeaderRow({{"#", true},
               {"step", false},
               {"arm", false},
               {"start [s]", true},
               {"end [s]", true},
               {"duration [s]", true},
               {"ended by", false},
               {"signal", false},
               {"value", true},
               {"threshold", true}});
  // the signal columns repeat, as numbers, a force threshold that ended a state
  p.Raw("<tbody>\n");
  for (size_t i = 0; i < run.steps.size(); ++i) {
    const StepRecord& s = run.steps[i];
    const bool skill = s.kind == "skill";
    p.Raw(StepFailed(run, i) ? "<tr class=\"failed\">" : skill ? "<tr class=\"sub\">" : "<tr>");
    p.Cell(std::to_string(i + 1), "n");
    p.Cell(skill ? s.skill + ": " + s.name : s.name, "name");
    p.Cell(s.arm);
    p.Cell(Fixed(s.t_start, 3), "n");
    p.Cell(Fixed(s.t_end, 3), "n");
    p.Cell(Fixed(s.t_end - s.t_start, 3), "n");
    p.Cell(s.fired_by, "why");
    const std::string sig = ThresholdSignal(s);
    p.Cell(sig);
    p.Cell(sig.empty() || !std::isfinite(s.signal) ? "" : Fixed(s.signal, 2) + SignalUnit(s), "n");
    p.Cell(sig.empty() ? ""
                       : (s.threshold > 0 ? "\xe2\x89\xa5 " : "\xe2\x89\xa4 ") +
                             Fixed(s.threshold, 2) + SignalUnit(s),
           "n");
    p.Raw("</tr>\n");
  }
  p.Raw("</tbody>\n</table>\n");

  if (!run.criteria.empty()) {
    p.Raw("<h2>Success criteria (simulator truth)</h2>\n<table>\n");
    p.HeaderRow({{"part frame", false},
                 {"target frame", false},
                 {"position error [mm]", true},
                 {"tolerance [mm]", true},
                 {"rotation error [deg]", true},
                 {"", false}});
    p.Raw("<tbody>\n");
    for (const CriterionResult& c : run.criteria) {
      p.Raw(c.ok ? "<tr>" : "<tr class=\"failed\">");
      p.Cell(c.part_frame);
      p.Cell(c.target_frame);
      p.Cell(Fixed(c.position_error * 1000.0, 3), "n");
      p.Cell(Fixed(c.tolerance * 1000.0, 3), "n");
      p.Cell(Fixed(c.rotation_error * 180.0 / M_PI, 2), "n");
      p.Cell(c.ok ? "ok" : "NOT OK");
      p.Raw("</tr>\n");
    }
    p.Raw("</tbody>\n</table>\n");
  }
  p.Raw("<p class=\"muted\">");
  p.Text("Logged arm " + (run.logged_arm.empty() ? std::string("-") : run.logged_arm) +
         ", F/T sensor " + (run.logged_sensor.empty() ? std::string("-") : run.logged_sensor) +
         ". Data: report.json (summary and tables), signals.csv (every 4 ms sample).");
  p.Raw("</p>\n");
  p.End();
  return p.str();
}

std::string TrialsReportHtml(const Project& project, const std::vector<RunResult>& runs,
                             const TrialsSummary& s, const std::vector<HtmlImage>& images) {
  Page p;
  const std::string headline = std::to_string(s.successes) + "/" + std::to_string(s.trials) +
                               " trials succeeded (" + Fixed(100.0 * s.success_rate, 1) + " %)";
  p.Begin(project.name + " - " + headline);
  Header(&p, project);
  p.Element("div", headline,
            s.successes == s.trials ? "banner ok"
            : s.successes == 0      ? "banner fail"
                                    : "banner partial");
  p.Raw("\n<div class=\"cards\">");
  p.Card("trials", std::to_string(s.trials));
  p.Card("success rate", Fixed(100.0 * s.success_rate, 1) + " %");
  if (!s.cycle_times.empty()) {
    p.Card("cycle time mean \xc2\xb1 std",
           Fixed(s.cycle_mean, 3) + " \xc2\xb1 " + Fixed(s.cycle_std, 3) + " s");
    p.Card("cycle time median", Fixed(s.cycle_median, 3) + " s");
    p.Card("cycle time min \xe2\x80\x93 max",
           Fixed(s.cycle_min, 3) + " \xe2\x80\x93 " + Fixed(s.cycle_max, 3) + " s");
  }
  if (s.cycle_times.empty()) p.Card("cycle time", "no successful trial");
  if (!runs.empty())
    p.Card("seeds",
           std::to_string(runs.front().seed) + " \xe2\x80\x93 " + std::to_string(runs.back().seed));
  p.Raw("</div>\n");
  if (!s.cycle_times.empty())
    p.Element(
        "p",
        "Cycle-time statistics are over the " + std::to_string(s.successes) + " successful trials.",
        "muted");

  for (const HtmlImage& im : images) p.Image(im);

  if (!s.tasks.empty()) {
    // thesis Table 3.1 over the trials, beside the project's reference times
    const bool refs = !project.task_reference_s.empty();
    p.Raw("<h2>Tasks</h2>\n");
    p.Element("p", "Task times over the " + std::to_string(s.successes) + " successful trials.",
              "muted");
    p.Raw("<table>\n");
    std::vector<std::pair<std::string, bool>> head = {
        {"task", false}, {"mean [s]", true}, {"min [s]", true}, {"max [s]", true}};
    if (refs) head.push_back({"reference [s]", true});
    p.HeaderRow(head);
    p.Raw("<tbody>\n");
    for (const TaskStats& t : s.tasks) {
      p.Raw("<tr>");
      p.Cell(t.name);
      p.Cell(Fixed(t.mean, 2), "n");
      p.Cell(Fixed(t.min, 2), "n");
      p.Cell(Fixed(t.max, 2), "n");
      if (refs) ReferenceCell(&p, project, t.name);
      p.Raw("</tr>\n");
    }
    p.Raw("</tbody>\n</table>\n");
  }

  p.Raw("<h2>Failures</h2>\n");
  if (s.failure_reasons.empty()) {
    p.Element("p", "No trial failed.");
  } else {
    p.Element("p", "Reasons that differ only in numbers are one group (numbers shown as #).",
              "muted");
    p.Raw("<table>\n");
    p.HeaderRow({{"reason", false}, {"trials", true}, {"seeds", false}, {"example", false}});
    p.Raw("<tbody>\n");
    for (const FailureGroupStats& g : s.failure_reasons) {
      std::string seeds;
      const size_t shown = std::min<size_t>(g.seeds.size(), 20);
      for (size_t k = 0; k < shown; ++k) seeds += (k ? ", " : "") + std::to_string(g.seeds[k]);
      if (shown < g.seeds.size())
        seeds += " and " + std::to_string(g.seeds.size() - shown) + " more";
      p.Raw("<tr>");
      p.Cell(g.reason, "why");
      p.Cell(std::to_string(g.count), "n");
      p.Cell(seeds);
      p.Cell(g.example, "why");
      p.Raw("</tr>\n");
    }
    p.Raw("</tbody>\n</table>\n");
  }

  p.Raw("<h2>Trials</h2>\n<table>\n");
  p.HeaderRow({{"seed", true},
               {"outcome", false},
               {"cycle time [s]", true},
               {"peak F/T force [N]", true},
               {"seat error [mm]", true}});
  p.Raw("<tbody>\n");
  for (const RunResult& r : runs) {
    p.Raw(r.success ? "<tr>" : "<tr class=\"failed\">");
    p.Cell(std::to_string(r.seed), "n");
    p.Cell(r.outcome, r.success ? nullptr : "why");
    p.Cell(Fixed(r.cycle_time_s, 3), "n");
    p.Cell(Fixed(r.peak_contact_force, 2), "n");
    p.Cell(r.criteria.empty() ? "" : Fixed(r.criteria[0].position_error * 1000.0, 3), "n");
    p.Raw("</tr>\n");
  }
  p.Raw("</tbody>\n</table>\n");
  p.End();
  return p.str();
}

}  // namespace fc
