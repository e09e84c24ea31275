#include "backend/library/skill_parameters.h"

#include <cmath>
#include <set>
#include <sstream>

#include <tinyxml2.h>

#include "station/errors.h"

namespace fc {
namespace {

// One place: the element, and the attribute ("" : the element's text).
struct Place {
  tinyxml2::XMLElement* element = nullptr;
  std::string attribute;
};

bool KeyMatches(const tinyxml2::XMLElement* e, const std::string& key) {
  for (const char* a : {"id", "name", "dir"})
    if (const char* v = e->Attribute(a); v != nullptr && key == v) return true;
  return false;
}

bool AllDigits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

// Resolves one path below `root`; "" on success, else why not.
std::string Resolve(tinyxml2::XMLElement* root, const std::string& path, Place* out) {
  tinyxml2::XMLElement* e = root;
  std::string rest = path;
  while (!rest.empty()) {
    const size_t slash = rest.find('/');
    const std::string step = rest.substr(0, slash);
    rest = slash == std::string::npos ? "" : rest.substr(slash + 1);
    if (step.empty()) return "an empty step";
    if (step[0] == '@') {
      if (!rest.empty()) return "\"" + step + "\" is not the last step";
      if (e->Attribute(step.c_str() + 1) == nullptr)
        return "<" + std::string(e->Name()) + "> has no attribute " + step;
      out->element = e;
      out->attribute = step.substr(1);
      return "";
    }
    std::string name = step, key;
    if (const size_t b = step.find('['); b != std::string::npos) {
      if (step.back() != ']') return "\"" + step + "\": a key is written name[key]";
      name = step.substr(0, b);
      key = step.substr(b + 1, step.size() - b - 2);
    }
    std::vector<tinyxml2::XMLElement*> found;
    int index = 0;
    for (tinyxml2::XMLElement* c = e->FirstChildElement(name.c_str()); c != nullptr;
         c = c->NextSiblingElement(name.c_str())) {
      ++index;
      if (key.empty() || (AllDigits(key) ? std::to_string(index) == key : KeyMatches(c, key)))
        found.push_back(c);
    }
    if (found.empty()) return "<" + std::string(e->Name()) + "> has no <" + step + ">";
    if (found.size() > 1)
      return "\"" + step + "\" is ambiguous (" + std::to_string(found.size()) +
             " elements): give a key, name[id] or name[N]";
    e = found.front();
  }
  out->element = e;
  return "";
}

std::string TextOf(const Place& p) {
  if (!p.attribute.empty()) return p.element->Attribute(p.attribute.c_str());
  const char* t = p.element->GetText();
  return t != nullptr ? t : "";
}

// The numbers of a place's text: "-30", "[ 420 , 10 , 38 ]", "0 0 1".
std::vector<double> NumbersIn(const std::string& text) {
  std::string s = text;
  for (char& c : s)
    if (c == '[' || c == ']' || c == ',') c = ' ';
  std::istringstream in(s);
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  if (!in.eof()) v.clear();
  return v;
}

// The parameter's value written the way the place writes its numbers.
std::string Formatted(const SkillParameter& p, const std::string& value, const std::string& old) {
  if (p.type != SkillParameter::Type::kVector3) return value;
  const std::vector<std::string> w = SplitWords(value);
  const size_t first = old.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && old[first] == '[') return "[ " + w[0] + " , " + w[1] + " , " + w[2] + " ]";
  return w[0] + " " + w[1] + " " + w[2];
}

void Load(tinyxml2::XMLDocument* doc, const SkillRecord& r, const std::string& file, int line) {
  if (doc->Parse(r.specification.c_str(), r.specification.size()) != tinyxml2::XML_SUCCESS ||
      doc->RootElement() == nullptr)
    throw InputError(file, line, "skill \"" + r.name + "\": specification", "is not XML");
}

std::vector<Place> Places(tinyxml2::XMLDocument* doc, const SkillRecord& r, const SkillParameter& p,
                          const std::string& file, int line) {
  std::vector<Place> places;
  for (const std::string& path : SplitWords(p.at)) {
    Place place;
    const std::string why = Resolve(doc->RootElement(), path, &place);
    if (!why.empty())
      throw InputError(file, line, "skill \"" + r.name + "\": parameter \"" + p.name + "\": at",
                       "\"" + path + "\": " + why);
    places.push_back(place);
  }
  return places;
}

}  // namespace

std::vector<std::string> ParameterTextAt(const SkillRecord& r, const SkillParameter& p,
                                         const std::string& file, int line) {
  tinyxml2::XMLDocument doc;
  Load(&doc, r, file, line);
  std::vector<std::string> texts;
  for (const Place& place : Places(&doc, r, p, file, line)) texts.push_back(TextOf(place));
  return texts;
}

void CheckParameterPlaces(const SkillRecord& r, const std::string& file, int line) {
  bool any = false;
  for (const SkillParameter& p : r.parameters) any |= !p.at.empty();
  if (!any) return;
  tinyxml2::XMLDocument doc;
  Load(&doc, r, file, line);
  for (const SkillParameter& p : r.parameters) {
    std::vector<double> want;
    CheckParameterValue(p, p.default_value, &want);   // ValidateRecord checked it first
    for (const Place& place : Places(&doc, r, p, file, line)) {
      const std::string text = TextOf(place);
      const bool numeric = p.type != SkillParameter::Type::kString && p.type != SkillParameter::Type::kBool;
      bool same = !numeric && text == p.default_value;
      if (numeric) {
        const std::vector<double> got = NumbersIn(text);
        same = got.size() == want.size();
        for (size_t i = 0; same && i < got.size(); ++i)
          same = std::abs(got[i] - want[i]) <= 1e-12 * std::max(1.0, std::abs(want[i]));
      }
      if (!same)
        throw InputError(file, line, "skill \"" + r.name + "\": parameter \"" + p.name + "\": default",
                         "\"" + p.default_value + "\" but the specification has \"" + text + "\" at " + p.at);
    }
  }
}

std::string ApplyParameters(const SkillRecord& r, const std::vector<ParameterValue>& values,
                            const std::string& file, const std::string& field) {
  if (values.empty()) return r.specification;
  tinyxml2::XMLDocument doc;
  Load(&doc, r, file, 0);
  std::set<std::string> given;
  for (const ParameterValue& v : values) {
    const std::string f = field + "/param[" + v.name + "]";
    const SkillParameter* p = nullptr;
    for (const SkillParameter& q : r.parameters)
      if (q.name == v.name) p = &q;
    if (p == nullptr) {
      std::string names;
      for (const SkillParameter& q : r.parameters)
        if (!q.at.empty()) names += (names.empty() ? "" : ", ") + q.name;
      throw InputError(file, v.line, f + "/@name",
                       "skill " + r.name + " v" + std::to_string(r.version) + " has no parameter '" + v.name +
                           "' (its parameters: " + (names.empty() ? "none" : names) + ")");
    }
    if (!given.insert(v.name).second) throw InputError(file, v.line, f, "given twice");
    if (p->at.empty())
      throw InputError(file, v.line, f, "'" + v.name + "' is set by the project's bindings, not by value (" +
                                            p->description + ")");
    const std::string why = CheckParameterValue(*p, v.value);
    if (!why.empty()) throw InputError(file, v.line, f + "/@value", why + (p->unit.empty() ? "" : " [" + p->unit + "]"));
    for (const Place& place : Places(&doc, r, *p, file, v.line)) {
      const std::string text = Formatted(*p, v.value, TextOf(place));
      if (!place.attribute.empty()) place.element->SetAttribute(place.attribute.c_str(), text.c_str());
      else place.element->SetText(text.c_str());
    }
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace fc
