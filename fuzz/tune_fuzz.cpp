// libFuzzer target: fish::config::LoadTuneFile on arbitrary bytes, written where a shipped tune
// file sits (its ../scenarios holds the shipped scenarios). Every input must either load or be
// refused with a message (no crash, no sanitizer report, no exception escaping); a tune file that
// loads must give a base scenario that loads (LoadTuneScenario).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "fish/config/tune_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = fish::fuzz::WriteInput(data, size, "input.yaml", "tune");
  auto t = fish::config::LoadTuneFile(file);
  if (!t.ok()) {
    if (t.error().message.empty()) std::abort();  // refused without saying why
    return 0;
  }
  auto sc = fish::config::LoadTuneScenario(t.value(), {});
  if (!sc.ok()) {
    std::fprintf(stderr, "a tune file that loads has a base scenario that does not: %s\n",
                 sc.error().message.c_str());
    std::abort();
  }
  return 0;
}
