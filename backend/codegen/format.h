#pragma once
// Deterministic text for generated files: fixed decimals with trailing zeros trimmed, no
// "-0", quaternions with a canonical sign, identifiers that RAPID and SCXML accept.

#include <string>

#include "station/transforms.h"

namespace fc::codegen {

// v rounded to `decimals` places, trailing zeros and a lone point trimmed: 87.6, 0, -3.
std::string Num(double v, int decimals = 6);
// "x y z" with Num each.
std::string NumList(const Vector3& v, int decimals = 6);

// The quaternion of R with w >= 0 (w = 0: the first non-zero of x, y, z positive), so the
// same rotation always prints the same four numbers.
Quaternion CanonicalQuaternion(const Matrix3& R);
// "w x y z" of CanonicalQuaternion.
std::string QuatWxyz(const Matrix3& R, int decimals = 6);

// A RAPID identifier (letters, digits, _; starts with a letter; at most 32 characters):
// other characters become '_', prefix is prepended, the tail is cut.
std::string RapidName(const std::string& prefix, const std::string& name);

// path relative to base when it lies below it, else path itself (generated files must not
// depend on where the checkout is).
std::string RelativePath(const std::string& path, const std::string& base);

}  // namespace fc::codegen
