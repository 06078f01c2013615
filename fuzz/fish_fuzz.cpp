// libFuzzer target: fish::config::LoadFishFile on arbitrary bytes. Every input must either load
// or be refused with a message (no crash, no sanitizer report, no exception escaping); a fish
// that loads must save (FishToYaml) to YAML that loads again.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "fish/config/scenario.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = fish::fuzz::WriteInput(data, size);
  auto f = fish::config::LoadFishFile(file);
  if (!f.ok()) {
    if (f.error().message.empty()) std::abort();  // refused without saying why
    return 0;
  }
  const std::string saved = fish::fuzz::WriteSibling(file, fish::config::FishToYaml(f.value()));
  auto again = fish::config::LoadFishFile(saved);
  if (!again.ok()) {
    std::fprintf(stderr, "a loaded fish saved to YAML that does not load: %s\n",
                 again.error().message.c_str());
    std::abort();
  }
  return 0;
}
