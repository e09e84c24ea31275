#include "backend/codegen/format.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace fc::codegen {

std::string Num(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  double r = std::round(v * scale) / scale;
  if (r == 0.0) r = 0.0;  // no "-0"
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, r);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string NumList(const Vector3& v, int decimals) {
  return Num(v.x(), decimals) + " " + Num(v.y(), decimals) + " " + Num(v.z(), decimals);
}

Quaternion CanonicalQuaternion(const Matrix3& R) {
  Quaternion q(R);
  q.normalize();
  constexpr double kZero = 1e-12;
  double lead = q.w();
  if (std::abs(lead) < kZero) {
    lead = std::abs(q.x()) >= kZero ? q.x() : std::abs(q.y()) >= kZero ? q.y() : q.z();
  }
  if (lead < 0) q.coeffs() = -q.coeffs();
  return q;
}

std::string QuatWxyz(const Matrix3& R, int decimals) {
  const Quaternion q = CanonicalQuaternion(R);
  return Num(q.w(), decimals) + " " + Num(q.x(), decimals) + " " + Num(q.y(), decimals) + " " +
         Num(q.z(), decimals);
}

std::string RapidName(const std::string& prefix, const std::string& name) {
  std::string s = prefix;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    s += ok ? c : '_';
  }
  if (s.empty() || !((s[0] >= 'a' && s[0] <= 'z') || (s[0] >= 'A' && s[0] <= 'Z'))) s = "x" + s;
  if (s.size() > 32) s.resize(32);
  return s;
}

std::string RelativePath(const std::string& path, const std::string& base) {
  namespace fs = std::filesystem;
  if (path.empty() || base.empty()) return path;
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::path(path), ec);
  const fs::path b = fs::weakly_canonical(fs::path(base), ec);
  const fs::path rel = p.lexically_relative(b);
  if (rel.empty() || *rel.begin() == "..") return path;
  return rel.generic_string();
}

}  // namespace fc::codegen
