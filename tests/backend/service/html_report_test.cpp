// report.html: well-formed, self-contained (images decode back to the PNGs), text escaped.

#include "backend/service/html_report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "backend/service/plot.h"

namespace fc {
namespace {

namespace fs = std::filesystem;

std::string TempDir(const std::string& name) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("fc_html_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// An independent base64 decoder (RFC 4648); throws on a character outside the alphabet.
std::string Base64Decode(const std::string& text) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    throw std::runtime_error(std::string("bad base64 character ") + c);
  };
  std::string out;
  unsigned bits = 0;
  int nbits = 0;
  for (char c : text) {
    if (c == '=') break;
    bits = (bits << 6) | static_cast<unsigned>(value(c));
    nbits += 6;
    if (nbits >= 8) {
      nbits -= 8;
      out += static_cast<char>((bits >> nbits) & 0xff);
    }
  }
  return out;
}

// Every element opened is closed, in order; void elements need no end tag; '<' only opens
// a tag and '&' only starts a character reference. Returns "" or what is wrong.
std::string CheckWellFormed(const std::string& html, std::set<std::string>* tags_seen) {
  static const std::set<std::string> kVoid = {"meta", "img", "br", "hr", "link", "input"};
  static const std::regex kEntity("^&(amp|lt|gt|quot|#39);");
  std::vector<std::string> stack;
  size_t i = 0;
  while (i < html.size()) {
    const char c = html[i];
    if (c == '&') {
      std::smatch m;
      const std::string rest = html.substr(i, 8);
      if (!std::regex_search(rest, m, kEntity)) return "bare & at " + std::to_string(i);
      i += m.length(0);
      continue;
    }
    if (c != '<') {
      ++i;
      continue;
    }
    if (html.compare(i, 9, "<!DOCTYPE") == 0) {
      i = html.find('>', i) + 1;
      continue;
    }
    const bool closing = i + 1 < html.size() && html[i + 1] == '/';
    size_t j = i + (closing ? 2 : 1);
    std::string name;
    while (j < html.size() && std::isalnum(static_cast<unsigned char>(html[j]))) name += html[j++];
    if (name.empty()) return "'<' that opens no tag at " + std::to_string(i);
    const size_t end = html.find('>', j);
    if (end == std::string::npos) return "unterminated tag " + name;
    const std::string attrs = html.substr(j, end - j);
    if (attrs.find('<') != std::string::npos) return "'<' inside tag " + name;
    if (std::count(attrs.begin(), attrs.end(), '"') % 2 != 0) return "unbalanced quotes in " + name;
    i = end + 1;
    if (closing) {
      if (stack.empty() || stack.back() != name)
        return "</" + name + "> closes " + (stack.empty() ? std::string("nothing") : stack.back());
      stack.pop_back();
      continue;
    }
    tags_seen->insert(name);
    if (kVoid.count(name)) continue;
    stack.push_back(name);
    if (name == "style" || name == "title") {  // raw text up to the end tag
      const size_t close = html.find("</" + name + ">", i);
      if (close == std::string::npos) return "unclosed " + name;
      if (name == "title" && html.substr(i, close - i).find('<') != std::string::npos)
        return "markup in title";
      i = close;
    }
  }
  if (!stack.empty()) return "unclosed <" + stack.back() + ">";
  return "";
}

struct EmbeddedImage {
  int width = 0, height = 0;  // the attributes
  std::string png;            // decoded bytes
};

// The value of attribute `name` in a tag's text, or "" (no regex: libstdc++'s recursion
// overflows on an image's base64 text).
std::string Attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const size_t at = tag.find(key);
  if (at == std::string::npos) return "";
  const size_t from = at + key.size();
  return tag.substr(from, tag.find('"', from) - from);
}

std::vector<EmbeddedImage> Images(const std::string& html) {
  std::vector<EmbeddedImage> out;
  const std::string prefix = "data:image/png;base64,";
  for (size_t at = html.find("<img "); at != std::string::npos; at = html.find("<img ", at + 1)) {
    const std::string tag = html.substr(at, html.find('>', at) + 1 - at);
    const std::string w = Attribute(tag, "width"), h = Attribute(tag, "height");
    const std::string src = Attribute(tag, "src");
    EXPECT_FALSE(w.empty() || h.empty()) << tag.substr(0, 200);
    EXPECT_EQ(src.rfind(prefix, 0), 0u) << tag.substr(0, 200);
    if (w.empty() || h.empty() || src.rfind(prefix, 0) != 0) continue;
    out.push_back({std::stoi(w), std::stoi(h), Base64Decode(src.substr(prefix.size()))});
  }
  return out;
}

// Each embedded image is a PNG of its stated size that is not blank.
void ExpectImagesDecode(const std::string& html, size_t expected, const std::string& dir) {
  const std::vector<EmbeddedImage> images = Images(html);
  ASSERT_EQ(images.size(), expected);
  for (size_t k = 0; k < images.size(); ++k) {
    const std::string path = (fs::path(dir) / ("decoded" + std::to_string(k) + ".png")).string();
    std::ofstream(path, std::ios::binary) << images[k].png;
    const PngPixels px = LoadPngPixels(path);
    EXPECT_EQ(px.width, images[k].width);
    EXPECT_EQ(px.height, images[k].height);
    EXPECT_GT(px.width, 300);
    EXPECT_GT(px.DistinctColors(), 50) << "image " << k << " looks blank";
  }
}

// Nothing is loaded from elsewhere and nothing runs.
void ExpectSelfContained(const std::string& html) {
  for (const char* bad : {"<script", "<link", "http://", "https://", "url(", "@import", "<iframe"})
    EXPECT_EQ(html.find(bad), std::string::npos) << bad;
  // an attribute (escaped text never has a raw quote)
  for (size_t at = html.find("src=\""); at != std::string::npos; at = html.find("src=\"", at + 1))
    EXPECT_EQ(html.compare(at, 20, "src=\"data:image/png;"), 0) << html.substr(at, 40);
}

const std::string kEvilName = "<b>\"box\" & 'fixture'</b>";
const std::string kEvilDesc = "desc <script>alert(1)</script> & more";
const std::string kEvilStep = "movel <img src=x onerror=alert(1)>";

Project EvilProject() {
  Project p;
  p.name = kEvilName;
  p.description = kEvilDesc;
  return p;
}

StepRecord Step(const std::string& name, const std::string& kind, double t0, double t1,
                const std::string& why) {
  StepRecord s;
  s.name = name;
  s.kind = kind;
  s.skill = kind == "skill" ? "ins<ert>" : "";
  s.arm = "yumi/left";
  s.t_start = t0;
  s.t_end = t1;
  s.fired_by = why;
  s.search_output = kind == "skill" ? 2 : -1;
  s.threshold = 3.0;
  s.signal = kind == "skill" ? 3.4 : NAN;
  return s;
}

RunResult EvilRun(bool success) {
  RunResult r;
  r.seed = 11;
  r.success = success;
  r.cycle_time_s = 2.0;
  r.peak_contact_force = 5.0;
  r.logged_arm = "yumi/left";
  r.logged_sensor = "ft<1>";
  r.steps = {Step(kEvilStep, "native", 0.0, 1.0, "done"),
             Step("z-search", "skill", 1.0, 2.0,
                  success ? "F_z >= 3.00 N (f1): value 3.40 N" : "timeout: F_z < 3 & \"x\" > 1")};
  r.outcome = success ? "succeeded" : "skill ins<ert>: timeout: F_z < 3 & \"x\" > 1";
  for (int k = 0; k <= 500; ++k) {
    RunSample s;
    s.t = 0.004 * k;
    s.step = s.t < 1.0 ? 0 : 1;
    for (int i = 0; i < 6; ++i) {
      s.y[i] = s.yd[i] = s.yd_d0[i] = s.ref[i] = s.step ? 0.01 * i : NAN;
      s.F_y[i] = s.step ? 3.4 * (s.t - 1.0) : NAN;
    }
    s.F_S_S = Vector6::Constant(s.step ? 3.4 * (s.t - 1.0) : 0.0);
    s.f_W = s.F_S_S.head<3>();
    r.samples.push_back(s);
  }
  CriterionResult c;
  c.part_frame = "part<frame>";
  c.target_frame = "target";
  c.position_error = 0.0003;
  c.tolerance = 0.0005;
  c.ok = true;
  r.criteria = {c};
  return r;
}

TEST(HtmlEscape, EscapesMarkupCharacters) {
  EXPECT_EQ(HtmlEscape("a<b>&\"c\"'d'"), "a&lt;b&gt;&amp;&quot;c&quot;&#39;d&#39;");
  EXPECT_EQ(HtmlEscape("plain text, 10 N"), "plain text, 10 N");
  EXPECT_EQ(HtmlEscape(""), "");
}

TEST(Base64, Rfc4648TestVectors) {
  EXPECT_EQ(Base64Encode(""), "");
  EXPECT_EQ(Base64Encode("f"), "Zg==");
  EXPECT_EQ(Base64Encode("fo"), "Zm8=");
  EXPECT_EQ(Base64Encode("foo"), "Zm9v");
  EXPECT_EQ(Base64Encode("foob"), "Zm9vYg==");
  EXPECT_EQ(Base64Encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(Base64Encode("foobar"), "Zm9vYmFy");
  std::string bytes;
  for (int i = 0; i < 256; ++i) bytes += static_cast<char>(i);
  EXPECT_EQ(Base64Decode(Base64Encode(bytes)), bytes);
}

TEST(RunReportHtml, WellFormedSelfContainedAndEscaped) {
  for (bool success : {true, false}) {
    SCOPED_TRACE(success);
    const std::string dir = TempDir(success ? "ok" : "fail");
    const ReportFiles f = WriteRunReport(EvilProject(), EvilRun(success), dir);
    EXPECT_EQ(f.html, (fs::path(dir) / "report.html").string());
    const std::string html = ReadText(f.html);
    std::set<std::string> tags;
    EXPECT_EQ(CheckWellFormed(html, &tags), "");
    for (const char* t : {"html", "head", "body", "style", "h1", "h2", "table", "img", "figure"})
      EXPECT_TRUE(tags.count(t)) << t;
    ExpectSelfContained(html);
    ExpectImagesDecode(html, 2, dir);  // forces and states
    // project and run text shows escaped, never as markup
    EXPECT_NE(html.find(HtmlEscape(kEvilName)), std::string::npos);
    EXPECT_NE(html.find(HtmlEscape(kEvilDesc)), std::string::npos);
    EXPECT_NE(html.find(HtmlEscape(kEvilStep)), std::string::npos);
    EXPECT_NE(html.find("part&lt;frame&gt;"), std::string::npos);
    EXPECT_EQ(html.find("<b>\"box\""), std::string::npos);
    EXPECT_EQ(html.find("onerror=alert(1)>"), std::string::npos);
    EXPECT_EQ(html.find("ins<ert>"), std::string::npos);
    EXPECT_EQ(html.find("ft<1>"), std::string::npos);
    if (success) {
      EXPECT_NE(html.find("banner ok"), std::string::npos);
      // the threshold that ended z-search, as numbers in the step table
      EXPECT_NE(html.find(">3.40 N<"), std::string::npos);
      EXPECT_NE(html.find(">\xe2\x89\xa5 3.00 N<"), std::string::npos);
    } else {
      // a timeout is not a threshold crossing: no signal value beside it
      EXPECT_EQ(html.find(">3.40 N<"), std::string::npos);
      EXPECT_NE(html.find("banner fail"), std::string::npos);
      EXPECT_NE(html.find(HtmlEscape(EvilRun(false).outcome)), std::string::npos);
      EXPECT_NE(html.find("tr class=\"failed\""), std::string::npos);
    }
    // the timing table's skill row and the cycle time
    EXPECT_NE(html.find("skill ins&lt;ert&gt;"), std::string::npos);
    EXPECT_NE(html.find(">2.000<"), std::string::npos);
  }
}

TEST(RunReportHtml, ShowsTheDroppedPhantomContactsOnlyWhenThereWereAny) {
  for (long dropped : {0L, 3L}) {
    SCOPED_TRACE(dropped);
    RunResult run = EvilRun(true);
    run.phantom_contacts_dropped = dropped;
    const std::string dir = TempDir("phantom" + std::to_string(dropped));
    const std::string html = ReadText(WriteRunReport(EvilProject(), run, dir).html);
    const size_t card = html.find("phantom box-box contacts dropped");
    if (dropped == 0) {
      EXPECT_EQ(card, std::string::npos);
    } else {
      ASSERT_NE(card, std::string::npos);
      EXPECT_EQ(html.find("<span class=\"v\">", card), html.find("<span class=\"v\">3</span>", card));
    }
    std::ifstream json_in(dir + "/report.json");
    EXPECT_EQ(nlohmann::json::parse(json_in)["phantom_box_contacts_dropped"], dropped);
  }
}

TEST(RunReportHtml, TaskTableShowsTheProjectsReferenceTimes) {
  // Two task rows, one with a reference time (thesis Table 3.1's): the column appears, the
  // row without one leaves it empty; report.json carries it as reference_s.
  Project p = EvilProject();
  p.task_reference_s["Pick box"] = 3.0;
  RunResult r = EvilRun(true);
  r.steps[0].task = "Pick box";
  r.steps[1].task = "Insert";
  const std::string dir = TempDir("refs");
  const ReportFiles f = WriteRunReport(p, r, dir);
  const std::string html = ReadText(f.html);
  std::set<std::string> tags;
  EXPECT_EQ(CheckWellFormed(html, &tags), "");
  EXPECT_NE(html.find("reference [s]"), std::string::npos);
  // the measured 1.00 s, then the reference 3.0, in the Pick box row
  const size_t row = html.find(">Pick box<");
  ASSERT_NE(row, std::string::npos);
  const std::string pick = html.substr(row, html.find("</tr>", row) - row);
  EXPECT_NE(pick.find(">1.00<"), std::string::npos) << pick;
  EXPECT_NE(pick.find(">3.0<"), std::string::npos) << pick;
  const size_t row2 = html.find(">Insert<");
  ASSERT_NE(row2, std::string::npos);
  const std::string insert = html.substr(row2, html.find("</tr>", row2) - row2);
  EXPECT_EQ(insert.find(">3.0<"), std::string::npos) << insert;
  const std::string json = ReadText(f.json);
  EXPECT_NE(json.find("\"reference_s\": 3.0"), std::string::npos);
  // without references there is no such column
  const std::string plain = ReadText(WriteRunReport(EvilProject(), r, TempDir("norefs")).html);
  EXPECT_EQ(plain.find("reference [s]"), std::string::npos);
}

TEST(RunReportHtml, MissingImageNamesThePath) {
  try {
    RunReportHtml(EvilProject(), EvilRun(true), {{"x", "/nonexistent-fc/forces.png"}});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-fc/forces.png"), std::string::npos);
  }
}

TEST(TrialsReportHtml, GroupsFailuresAndListsEveryTrial) {
  std::vector<RunResult> runs;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    RunResult r;
    r.seed = seed;
    r.success = seed % 2 == 1;
    r.cycle_time_s = 4.0 + 0.1 * seed;
    r.outcome = r.success ? "succeeded"
                          : "skill s<1>: timeout: state y-search ran 1" + std::to_string(seed) +
                                ".0 s without F_y >= 3.00 N";
    runs.push_back(r);
  }
  const TrialsSummary s = SummarizeTrials(runs);
  ASSERT_EQ(s.failure_reasons.size(), 1u);
  const std::string dir = TempDir("trials");
  const TrialsReportFiles f = WriteTrialsReport(EvilProject(), runs, s, dir);
  const std::string html = ReadText(f.html);
  std::set<std::string> tags;
  EXPECT_EQ(CheckWellFormed(html, &tags), "");
  ExpectSelfContained(html);
  ExpectImagesDecode(html, 1, dir);  // trials.png
  EXPECT_NE(html.find("3/5 trials succeeded (60.0 %)"), std::string::npos);
  EXPECT_NE(html.find("banner partial"), std::string::npos);
  EXPECT_NE(html.find(HtmlEscape(s.failure_reasons[0].reason)), std::string::npos);
  EXPECT_NE(html.find(">2, 4<"), std::string::npos);  // the group's seeds
  for (const RunResult& r : runs) EXPECT_NE(html.find(HtmlEscape(r.outcome)), std::string::npos);
  EXPECT_EQ(html.find("s<1>"), std::string::npos);
  // cycle-time statistics of the successes: 4.1, 4.3, 4.5
  EXPECT_NE(html.find("4.300 \xc2\xb1 0.200 s"), std::string::npos);
  // one row per trial in the trials table
  const size_t table = html.find("<h2>Trials</h2>");
  ASSERT_NE(table, std::string::npos);
  size_t rows = 0;
  for (size_t at = html.find("<tr", table); at != std::string::npos; at = html.find("<tr", at + 1))
    ++rows;
  EXPECT_EQ(rows, runs.size() + 1);  // + the header row
}

TEST(TrialsReportHtml, TaskTimesOverTheSuccessfulTrialsBesideTheReference) {
  // Seeds 1..4; the even ones fail. Task "Pick" takes 1.0 + 0.5 seed s: the successes 1.5 and
  // 2.5 s (mean 2.0), the failures' 2.0 and 3.0 s do not count.
  std::vector<RunResult> runs;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    RunResult r;
    r.seed = seed;
    r.success = seed % 2 == 1;
    r.outcome = r.success ? "succeeded" : "failed: x";
    StepRecord a;
    a.name = "movel a";
    a.kind = "native";
    a.arm = "yumi/left";
    a.task = "Pick";
    a.t_start = 0.5;
    a.t_end = 1.5 + 0.5 * seed;
    r.steps = {a};
    r.cycle_time_s = a.t_end;
    runs.push_back(r);
  }
  const TrialsSummary s = SummarizeTrials(runs);
  ASSERT_EQ(s.tasks.size(), 1u);
  EXPECT_EQ(s.tasks[0].runs, 2);
  EXPECT_DOUBLE_EQ(s.tasks[0].mean, 2.0);
  EXPECT_DOUBLE_EQ(s.tasks[0].min, 1.5);
  EXPECT_DOUBLE_EQ(s.tasks[0].max, 2.5);
  Project p = EvilProject();
  p.task_reference_s["Pick"] = 3.0;
  const std::string dir = TempDir("trial-tasks");
  const TrialsReportFiles f = WriteTrialsReport(p, runs, s, dir);
  const std::string html = ReadText(f.html);
  std::set<std::string> tags;
  EXPECT_EQ(CheckWellFormed(html, &tags), "");
  const size_t row = html.find(">Pick<");
  ASSERT_NE(row, std::string::npos);
  const std::string pick = html.substr(row, html.find("</tr>", row) - row);
  for (const char* cell : {">2.00<", ">1.50<", ">2.50<", ">3.0<"})
    EXPECT_NE(pick.find(cell), std::string::npos) << cell << " in " << pick;
  const std::string json = ReadText(f.json);
  EXPECT_NE(json.find("\"mean_s\": 2.0"), std::string::npos);
  EXPECT_NE(json.find("\"reference_s\": 3.0"), std::string::npos);
}

}  // namespace
}  // namespace fc
