// libFuzzer target: fishsim compare's CSV reader (tools/fishsim/csv_compare.cpp) on arbitrary
// bytes. A file compared with itself must agree (status 0) or be refused with a message (status
// 2); it may differ (status 1) only where a cell is a NaN or an infinity (inf - inf is NaN, and
// NaN counts as a mismatch by design).

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fishsim/csv_compare.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = fish::fuzz::WriteInput(data, size, "input.csv");
  const fishsim::CompareResult r = fishsim::CompareCsv(file, file, {}, {});
  if (r.status == 2 && r.message.empty()) std::abort();  // refused without saying why
  if (r.status == 1) {
    std::string text(reinterpret_cast<const char*>(data), size);
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (text.find("nan") == std::string::npos && text.find("inf") == std::string::npos) {
      std::fprintf(stderr, "a file differs from itself: %s\n", r.message.c_str());
      std::abort();
    }
  }
  if (r.status < 0 || r.status > 2) std::abort();
  return 0;
}
