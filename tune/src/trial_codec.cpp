// Trials as bytes between MPI ranks: fixed-width fields in this machine's byte order (the
// ranks of one job run the same build), doubles copied bit for bit.

#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "fish/tune/trial.h"

namespace fish::tune {
namespace {

template <typename T>
void Put(std::string& out, const T& v) {
  char buf[sizeof(T)];
  std::memcpy(buf, &v, sizeof(T));
  out.append(buf, sizeof(T));
}

void PutString(std::string& out, const std::string& s) {
  Put<std::uint64_t>(out, s.size());
  out += s;
}

void PutDoubles(std::string& out, const std::vector<double>& v) {
  Put<std::uint64_t>(out, v.size());
  for (double x : v) Put(out, x);
}

// Reads fields in order from the bytes; throws when they run out.
class Reader {
 public:
  explicit Reader(const std::string& bytes) : bytes_(bytes) {}
  template <typename T>
  T Get() {
    Need(sizeof(T));
    T v;
    std::memcpy(&v, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  std::string GetString() {
    const auto n = static_cast<size_t>(Get<std::uint64_t>());
    Need(n);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  std::vector<double> GetDoubles() {
    const auto n = static_cast<size_t>(Get<std::uint64_t>());
    Need(n * sizeof(double));
    std::vector<double> v(n);
    for (double& x : v) x = Get<double>();
    return v;
  }
  bool AtEnd() const { return at_ == bytes_.size(); }

 private:
  void Need(size_t n) const {
    if (bytes_.size() - at_ < n) throw std::runtime_error("DecodeTrial: the bytes end early");
  }
  const std::string& bytes_;
  size_t at_ = 0;
};

}  // namespace

std::string EncodeTrial(const Trial& t) {
  std::string out;
  PutDoubles(out, t.values);
  Put(out, t.objective);
  Put(out, t.penalty);
  Put<std::uint8_t>(out, t.feasible ? 1 : 0);
  Put<std::int32_t>(out, static_cast<std::int32_t>(t.status));
  PutString(out, t.failure);
  PutDoubles(out, t.figures);
  PutString(out, t.state_hash);
  return out;
}

Trial DecodeTrial(const std::string& bytes) {
  Reader in(bytes);
  Trial t;
  t.values = in.GetDoubles();
  t.objective = in.Get<double>();
  t.penalty = in.Get<double>();
  t.feasible = in.Get<std::uint8_t>() != 0;
  t.status = static_cast<TrialStatus>(in.Get<std::int32_t>());
  t.failure = in.GetString();
  t.figures = in.GetDoubles();
  t.state_hash = in.GetString();
  if (!in.AtEnd()) throw std::runtime_error("DecodeTrial: bytes left over");
  return t;
}

}  // namespace fish::tune
