#pragma once
// FNV-1a (64-bit) and hexadecimal text of a 64-bit value (internal to fish::world): checkpoint
// checksums, scenario fingerprints and the world's state hash.

#include <cstdint>
#include <cstdio>
#include <string>

namespace fish::world::internal {

inline constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
inline constexpr std::uint64_t kFnvPrime = 1099511628211ull;

/// Folds n bytes into the FNV-1a hash h.
inline std::uint64_t Fnv(std::uint64_t h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < n; ++k) {
    h ^= p[k];
    h *= kFnvPrime;
  }
  return h;
}
/// FNV-1a of a text.
inline std::uint64_t Fnv(const std::string& text) {
  return Fnv(kFnvOffset, text.data(), text.size());
}

/// 16 lower-case hexadecimal digits.
inline std::string Hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace fish::world::internal
