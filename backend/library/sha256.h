#pragma once
// SHA-256 (FIPS 180-4), for the content hash of skill records. Small and dependency-free;
// speed does not matter at a few kilobytes per skill.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace fc {

std::array<uint8_t, 32> Sha256(std::string_view data);
std::string Sha256Hex(std::string_view data);  // 64 lowercase hex digits

}  // namespace fc
