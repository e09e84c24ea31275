#pragma once
// Strict reading of XML elements: every attribute and child must be known, numbers must be
// numbers, and each problem is an InputError naming file:line:field.

#include <tinyxml2.h>

#include <initializer_list>
#include <string>
#include <vector>

#include "station/transforms.h"

namespace fc::xmlio {

std::vector<double> ParseNumbers(const char* text, const std::string& file, int line,
                                 const std::string& field);
double ParseNumber(const char* text, const std::string& file, int line,
                   const std::string& field);
Vector3 ParseVector3(const char* text, const std::string& file, int line,
                     const std::string& field);

class Element {
 public:
  Element(const tinyxml2::XMLElement* e, std::string file, std::string path);

  // Fails on any attribute not in `allowed`.
  void AllowAttributes(std::initializer_list<const char*> allowed) const;
  // Fails on any child element whose name is not in `allowed`.
  void AllowChildren(std::initializer_list<const char*> allowed) const;
  void AllowChildren(const std::vector<const char*>& allowed) const;

  bool Has(const char* attr) const;
  std::string String(const char* attr) const;                      // required
  std::string String(const char* attr, const std::string& def) const;
  double Number(const char* attr) const;                           // required
  double Number(const char* attr, double def) const;
  bool Bool(const char* attr, bool def) const;                     // "true" or "false"
  Vector3 Vec3(const char* attr, const Vector3& def) const;
  std::vector<double> Numbers(const char* attr) const;             // required
  // Pose from xyz [m] and rpy_deg [deg] (R = Rz Ry Rx, URDF convention).
  Isometry3 Pose() const;

  std::vector<Element> Children(const char* name = nullptr) const;  // nullptr: all
  std::string Text() const;  // the element's text, "" when it has none
  int line() const { return e_->GetLineNum(); }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  std::string Name() const { return e_->Name(); }
  [[noreturn]] void Fail(const std::string& field, const std::string& message) const;

 private:
  const tinyxml2::XMLElement* e_;
  std::string file_;
  std::string path_;
};

// Loads an XML file (the document outlives the returned root); throws InputError with the
// parser's line on malformed XML, or naming the path when it cannot be read.
const tinyxml2::XMLElement* LoadDocument(tinyxml2::XMLDocument* doc, const std::string& path,
                                         const std::string& expected_root);
const tinyxml2::XMLElement* ParseDocument(tinyxml2::XMLDocument* doc, const std::string& xml,
                                          const std::string& file_label,
                                          const std::string& expected_root);

std::string ReadFile(const std::string& path);  // throws InputError naming the path

// Formatting helpers for writers.
std::string FormatNumber(double v);
std::string FormatVector(const Vector3& v);
std::string FormatPoseAttributes(const Isometry3& X);  // xyz="..." rpy_deg="..."
// The same with a prefix: <prefix>xyz="..." <prefix>rpy_deg="...".
std::string FormatPoseAttributes(const Isometry3& X, const std::string& prefix);

}  // namespace fc::xmlio
