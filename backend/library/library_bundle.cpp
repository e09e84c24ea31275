#include "backend/library/library_bundle.h"

#include <algorithm>
#include <cmath>

#include <tinyxml2.h>

#include "station/errors.h"
#include "station/xml_util.h"

namespace fc {
namespace {

using xmlio::Element;

std::string Escape(const std::string& s, bool attribute) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += attribute ? "&quot;" : "\""; break;
      case '\n': out += attribute ? "&#10;" : "\n"; break;
      case '\t': out += attribute ? "&#9;" : "\t"; break;
      case '\r': out += "&#13;"; break;
      default: out += c;
    }
  }
  return out;
}

void Attr(std::string* out, const char* name, const std::string& value) {
  *out += ' ';
  *out += name;
  *out += "=\"";
  *out += Escape(value, true);
  *out += '"';
}

// "]]>" cannot appear in a CDATA section: it is split across two.
std::string Cdata(const std::string& s) {
  std::string out = "<![CDATA[";
  size_t start = 0;
  for (size_t i; (i = s.find("]]>", start)) != std::string::npos; start = i + 2)
    out += s.substr(start, i + 2 - start) + "]]><![CDATA[";
  out += s.substr(start);
  out += "]]>";
  return out;
}

// All text children, CDATA or not, joined (a split CDATA section reads back whole).
std::string AllText(const tinyxml2::XMLElement* e) {
  std::string s;
  for (const tinyxml2::XMLNode* n = e->FirstChild(); n; n = n->NextSibling())
    if (const tinyxml2::XMLText* t = n->ToText()) s += t->Value();
  return s;
}

int Integer(const Element& e, const char* attr, int def, bool required) {
  if (!required && !e.Has(attr)) return def;
  const double v = e.Number(attr);
  if (v != std::floor(v) || std::abs(v) > 2e9) e.Fail(std::string("@") + attr, "not an integer");
  return static_cast<int>(v);
}

bool Bool(const Element& e, const char* attr, bool def) {
  if (!e.Has(attr)) return def;
  const std::string v = e.String(attr);
  if (v != "true" && v != "false") e.Fail(std::string("@") + attr, "expected true or false, got \"" + v + "\"");
  return v == "true";
}

SkillRecord ParseSkill(const tinyxml2::XMLElement* raw, const std::string& file) {
  const Element e(raw, file, "skill");
  e.AllowAttributes({"name", "version", "hash", "matings"});
  e.AllowChildren({"description", "requires", "parameter", "specification", "provenance"});
  SkillRecord r;
  r.name = e.String("name");
  const std::string path = "skill[" + r.name + "]";
  const Element se(raw, file, path);
  r.version = Integer(se, "version", 0, true);
  if (r.version < 1) se.Fail("@version", "must be >= 1");
  r.matings = SplitWords(se.String("matings", ""));

  const auto one = [&](const char* name, bool required) -> const tinyxml2::XMLElement* {
    const tinyxml2::XMLElement* c = raw->FirstChildElement(name);
    if (!c && required) se.Fail(std::string("<") + name + ">", "missing");
    if (c && c->NextSiblingElement(name))
      Element(c->NextSiblingElement(name), file, path + "/" + name).Fail("", "only one allowed");
    return c;
  };
  if (const auto* d = one("description", false)) r.description = AllText(d);

  const Element q(one("requires", true), file, path + "/requires");
  q.AllowAttributes({"robots", "arms", "grippers", "force_sensing", "fixture"});
  r.requirements.robot_kinds = SplitWords(q.String("robots", ""));
  r.requirements.arms = Integer(q, "arms", 1, false);
  r.requirements.grippers = SplitWords(q.String("grippers", ""));
  r.requirements.force_sensing = SplitWords(q.String("force_sensing"));
  r.requirements.fixture = Bool(q, "fixture", false);

  for (const tinyxml2::XMLElement* p = raw->FirstChildElement("parameter"); p;
       p = p->NextSiblingElement("parameter")) {
    const Element pe(p, file, path + "/parameter");
    pe.AllowAttributes({"name", "type", "unit", "default", "min", "max", "visibility", "description", "at"});
    SkillParameter sp;
    sp.name = pe.String("name");
    const Element pn(p, file, path + "/parameter[" + sp.name + "]");
    const std::string type = pn.String("type");
    if (!ParseParameterType(type, &sp.type))
      pn.Fail("@type", "unknown type \"" + type + "\" (double, int, string, bool, vector3)");
    sp.unit = pn.String("unit", "");
    sp.default_value = pn.String("default");
    if (pn.Has("min")) sp.min = pn.Number("min");
    if (pn.Has("max")) sp.max = pn.Number("max");
    const std::string vis = pn.String("visibility", "basic");
    if (vis != "basic" && vis != "expert")
      pn.Fail("@visibility", "expected basic or expert, got \"" + vis + "\"");
    sp.expert = vis == "expert";
    sp.description = pn.String("description", "");
    sp.at = pn.String("at", "");
    r.parameters.push_back(std::move(sp));
  }

  const tinyxml2::XMLElement* spec_raw = one("specification", true);
  const Element spec(spec_raw, file, path + "/specification");
  spec.AllowAttributes({"format"});
  spec.AllowChildren({});
  r.format = spec.String("format");
  r.specification = AllText(spec_raw);

  if (const auto* pr = one("provenance", false)) {
    const Element pe(pr, file, path + "/provenance");
    pe.AllowAttributes({"author", "created", "runs", "successes", "mean_cycle_time_s", "last_run"});
    r.provenance.author = pe.String("author", "");
    r.provenance.created = pe.String("created", "");
    r.provenance.runs = Integer(pe, "runs", 0, false);
    r.provenance.successes = Integer(pe, "successes", 0, false);
    r.provenance.mean_cycle_time_s = pe.Number("mean_cycle_time_s", 0.0);
    r.provenance.last_run = pe.String("last_run", "");
    if (r.provenance.runs < 0 || r.provenance.successes < 0 ||
        r.provenance.successes > r.provenance.runs)
      pe.Fail("@successes", "needs 0 <= successes <= runs");
  }

  ValidateRecord(r, file, raw->GetLineNum(), spec_raw->GetLineNum());
  r.content_hash = ContentHash(r);
  if (e.Has("hash") && e.String("hash") != r.content_hash)
    se.Fail("@hash", "does not match the content (file says " + e.String("hash") +
                         ", content hashes to " + r.content_hash + ")");
  return r;
}

}  // namespace

std::string WriteBundle(std::vector<SkillRecord> records) {
  std::sort(records.begin(), records.end(), [](const SkillRecord& a, const SkillRecord& b) {
    return a.name != b.name ? a.name < b.name : a.version < b.version;
  });
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<skill_library version=\"" +
                    std::to_string(kBundleFormatVersion) + "\">\n";
  for (const SkillRecord& r : records) {
    out += "  <skill";
    Attr(&out, "name", r.name);
    Attr(&out, "version", std::to_string(r.version));
    Attr(&out, "hash", ContentHash(r));
    if (!r.matings.empty()) Attr(&out, "matings", JoinWords(r.matings));
    out += ">\n";
    if (!r.description.empty()) out += "    <description>" + Escape(r.description, false) + "</description>\n";
    const DeviceRequirements& q = r.requirements;
    out += "    <requires";
    if (!q.robot_kinds.empty()) Attr(&out, "robots", JoinWords(q.robot_kinds));
    Attr(&out, "arms", std::to_string(q.arms));
    if (!q.grippers.empty()) Attr(&out, "grippers", JoinWords(q.grippers));
    Attr(&out, "force_sensing", JoinWords(q.force_sensing));
    Attr(&out, "fixture", q.fixture ? "true" : "false");
    out += "/>\n";
    for (const SkillParameter& p : r.parameters) {
      out += "    <parameter";
      Attr(&out, "name", p.name);
      Attr(&out, "type", ToString(p.type));
      if (!p.unit.empty()) Attr(&out, "unit", p.unit);
      Attr(&out, "default", p.default_value);
      if (p.min) Attr(&out, "min", FormatDouble(*p.min));
      if (p.max) Attr(&out, "max", FormatDouble(*p.max));
      Attr(&out, "visibility", p.expert ? "expert" : "basic");
      if (!p.description.empty()) Attr(&out, "description", p.description);
      if (!p.at.empty()) Attr(&out, "at", p.at);
      out += "/>\n";
    }
    out += "    <specification";
    Attr(&out, "format", r.format);
    out += ">" + Cdata(r.specification) + "</specification>\n";
    const Provenance& pv = r.provenance;
    out += "    <provenance";
    Attr(&out, "author", pv.author);
    Attr(&out, "created", pv.created);
    Attr(&out, "runs", std::to_string(pv.runs));
    Attr(&out, "successes", std::to_string(pv.successes));
    Attr(&out, "mean_cycle_time_s", FormatDouble(pv.mean_cycle_time_s));
    Attr(&out, "last_run", pv.last_run);
    out += "/>\n  </skill>\n";
  }
  out += "</skill_library>\n";
  return out;
}

std::vector<SkillRecord> ParseBundle(const std::string& xml, const std::string& file) {
  tinyxml2::XMLDocument doc;
  const tinyxml2::XMLElement* root = xmlio::ParseDocument(&doc, xml, file, "skill_library");
  const Element re(root, file, "skill_library");
  re.AllowAttributes({"version"});
  re.AllowChildren({"skill"});
  const double version = re.Number("version");
  if (version != kBundleFormatVersion)
    re.Fail("@version", "unsupported skill library bundle version " + xmlio::FormatNumber(version) +
                            " (this forcecell reads " + std::to_string(kBundleFormatVersion) + ")");
  std::vector<SkillRecord> records;
  for (const tinyxml2::XMLElement* s = root->FirstChildElement("skill"); s;
       s = s->NextSiblingElement("skill")) {
    SkillRecord r = ParseSkill(s, file);
    for (const SkillRecord& o : records)
      if (o.name == r.name && o.version == r.version)
        throw InputError(file, s->GetLineNum(), "skill[" + r.name + "]/@version",
                         "version " + std::to_string(r.version) + " appears twice");
    records.push_back(std::move(r));
  }
  return records;
}

std::vector<SkillRecord> LoadBundle(const std::string& path) {
  return ParseBundle(xmlio::ReadFile(path), path);
}

}  // namespace fc
