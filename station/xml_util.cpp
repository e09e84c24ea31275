#include "station/xml_util.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "station/errors.h"
#include <algorithm>

namespace fc::xmlio {

namespace {
template <class List>
bool InList(const char* name, const List& list) {
  for (const char* a : list)
    if (std::string(a) == name) return true;
  return false;
}
}  // namespace

std::vector<double> ParseNumbers(const char* text, const std::string& file, int line,
                                 const std::string& field) {
  std::vector<double> out;
  if (text == nullptr) return out;
  const char* p = text;
  while (*p) {
    while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r' || *p == ',') ++p;
    if (!*p) break;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(p, &end);
    if (end == p || errno == ERANGE || !std::isfinite(v) ||
        (*end && *end != ' ' && *end != ',' && *end != '\t' && *end != '\n' && *end != '\r')) {
      throw InputError(file, line, field, std::string("not a number: '") + text + "'");
    }
    out.push_back(v);
    p = end;
  }
  return out;
}

double ParseNumber(const char* text, const std::string& file, int line,
                   const std::string& field) {
  const std::vector<double> v = ParseNumbers(text, file, line, field);
  if (v.size() != 1)
    throw InputError(file, line, field,
                     std::string("expected one number, got '") + (text ? text : "") + "'");
  return v[0];
}

Vector3 ParseVector3(const char* text, const std::string& file, int line,
                     const std::string& field) {
  const std::vector<double> v = ParseNumbers(text, file, line, field);
  if (v.size() != 3)
    throw InputError(file, line, field,
                     "expected 3 numbers, got " + std::to_string(v.size()));
  return {v[0], v[1], v[2]};
}

Element::Element(const tinyxml2::XMLElement* e, std::string file, std::string path)
    : e_(e), file_(std::move(file)), path_(std::move(path)) {}

void Element::Fail(const std::string& field, const std::string& message) const {
  throw InputError(file_, line(), path_ + (field.empty() ? "" : "/" + field), message);
}

void Element::AllowAttributes(std::initializer_list<const char*> allowed) const {
  for (const tinyxml2::XMLAttribute* a = e_->FirstAttribute(); a; a = a->Next()) {
    if (!InList(a->Name(), allowed)) Fail(std::string("@") + a->Name(), "unknown attribute");
  }
}

void Element::AllowChildren(std::initializer_list<const char*> allowed) const {
  AllowChildren(std::vector<const char*>(allowed));
}

void Element::AllowChildren(const std::vector<const char*>& allowed) const {
  for (const tinyxml2::XMLElement* c = e_->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (!InList(c->Name(), allowed))
      throw InputError(file_, c->GetLineNum(), path_ + "/" + c->Name(), "unknown element");
  }
}

bool Element::Has(const char* attr) const { return e_->Attribute(attr) != nullptr; }

std::string Element::String(const char* attr) const {
  const char* v = e_->Attribute(attr);
  if (v == nullptr) Fail(std::string("@") + attr, "missing required attribute");
  return v;
}

std::string Element::String(const char* attr, const std::string& def) const {
  const char* v = e_->Attribute(attr);
  return v ? std::string(v) : def;
}

double Element::Number(const char* attr) const {
  const char* v = e_->Attribute(attr);
  if (v == nullptr) Fail(std::string("@") + attr, "missing required attribute");
  return ParseNumber(v, file_, line(), path_ + "/@" + attr);
}

double Element::Number(const char* attr, double def) const {
  return Has(attr) ? Number(attr) : def;
}

bool Element::Bool(const char* attr, bool def) const {
  if (!Has(attr)) return def;
  const std::string v = String(attr);
  if (v != "true" && v != "false") Fail(std::string("@") + attr, "must be true or false");
  return v == "true";
}

Vector3 Element::Vec3(const char* attr, const Vector3& def) const {
  const char* v = e_->Attribute(attr);
  if (v == nullptr) return def;
  return ParseVector3(v, file_, line(), path_ + "/@" + attr);
}

std::vector<double> Element::Numbers(const char* attr) const {
  const char* v = e_->Attribute(attr);
  if (v == nullptr) Fail(std::string("@") + attr, "missing required attribute");
  return ParseNumbers(v, file_, line(), path_ + "/@" + attr);
}

Isometry3 Element::Pose() const {
  const Vector3 xyz = Vec3("xyz", Vector3::Zero());
  const Vector3 rpy = Vec3("rpy_deg", Vector3::Zero()) * (M_PI / 180.0);
  return XyzRpy(xyz, rpy);
}

std::vector<Element> Element::Children(const char* name) const {
  std::vector<Element> out;
  for (const tinyxml2::XMLElement* c = e_->FirstChildElement(name); c;
       c = c->NextSiblingElement(name)) {
    std::string p = path_ + "/" + c->Name();
    if (const char* n = c->Attribute("name")) p += "[" + std::string(n) + "]";
    out.emplace_back(c, file_, p);
  }
  return out;
}

std::string Element::Text() const {
  const char* t = e_->GetText();
  return t ? std::string(t) : std::string();
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot read file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const tinyxml2::XMLElement* ParseDocument(tinyxml2::XMLDocument* doc, const std::string& xml,
                                          const std::string& file_label,
                                          const std::string& expected_root) {
  if (doc->Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw InputError(file_label, doc->ErrorLineNum(), "", std::string("malformed XML: ") +
                                                             doc->ErrorName());
  }
  const tinyxml2::XMLElement* root = doc->RootElement();
  if (root == nullptr || expected_root != root->Name()) {
    throw InputError(file_label, root ? root->GetLineNum() : 1, root ? root->Name() : "",
                     "expected root element <" + expected_root + ">");
  }
  return root;
}

const tinyxml2::XMLElement* LoadDocument(tinyxml2::XMLDocument* doc, const std::string& path,
                                         const std::string& expected_root) {
  return ParseDocument(doc, ReadFile(path), path, expected_root);
}

std::string FormatNumber(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::string FormatVector(const Vector3& v) {
  return FormatNumber(v.x()) + " " + FormatNumber(v.y()) + " " + FormatNumber(v.z());
}

std::string FormatPoseAttributes(const Isometry3& X) { return FormatPoseAttributes(X, ""); }

std::string FormatPoseAttributes(const Isometry3& X, const std::string& prefix) {
  const Matrix3 R = X.linear();
  // URDF rpy from R = Rz(y) Ry(p) Rx(r).
  const double pitch = std::asin(-std::clamp(R(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return prefix + "xyz=\"" + FormatVector(X.translation()) + "\" " + prefix + "rpy_deg=\"" +
         FormatVector(Vector3(roll, pitch, yaw) * (180.0 / M_PI)) + "\"";
}

}  // namespace fc::xmlio
