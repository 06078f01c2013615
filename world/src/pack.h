#pragma once
// Flattening meter states into numbers for checkpoints (internal to fish::world). Doubles are
// copied exactly; integers and flags go through double, exact up to 2^53.

#include <cstdint>
#include <vector>

#include "fish/sim/types.h"

namespace fish::world::internal {

/// Appends values to a vector of doubles.
class Packer {
 public:
  explicit Packer(std::vector<double>& out) : out_(out) {}
  Packer& operator<<(double v) {
    out_.push_back(v);
    return *this;
  }
  Packer& operator<<(std::int64_t v) { return *this << static_cast<double>(v); }
  Packer& operator<<(int v) { return *this << static_cast<double>(v); }
  Packer& operator<<(bool v) { return *this << (v ? 1.0 : 0.0); }
  Packer& operator<<(const sim::Vec3& v) { return *this << v.x() << v.y() << v.z(); }

 private:
  std::vector<double>& out_;
};

/// Reads them back in the same order; ok() turns false when the numbers run out.
class Unpacker {
 public:
  Unpacker(const std::vector<double>& in, size_t& pos) : in_(in), pos_(pos) {}
  Unpacker& operator>>(double& v) {
    if (pos_ < in_.size())
      v = in_[pos_++];
    else
      ok_ = false;
    return *this;
  }
  Unpacker& operator>>(std::int64_t& v) {
    double d = 0;
    *this >> d;
    v = static_cast<std::int64_t>(d);
    return *this;
  }
  Unpacker& operator>>(int& v) {
    double d = 0;
    *this >> d;
    v = static_cast<int>(d);
    return *this;
  }
  Unpacker& operator>>(bool& v) {
    double d = 0;
    *this >> d;
    v = d != 0;
    return *this;
  }
  Unpacker& operator>>(sim::Vec3& v) { return *this >> v.x() >> v.y() >> v.z(); }
  bool ok() const { return ok_; }

 private:
  const std::vector<double>& in_;
  size_t& pos_;
  bool ok_ = true;
};

}  // namespace fish::world::internal
