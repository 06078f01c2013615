// libFuzzer target: fish::config::LoadScenarioFile on arbitrary bytes. Every input must either
// load or be refused with a message (no crash, no sanitizer report, no exception escaping); a
// scenario that loads must save (ScenarioToYaml) to YAML that loads again.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "fish/config/scenario.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = fish::fuzz::WriteInput(data, size);
  (void)fish::config::DetectFileKind(file);
  auto sc = fish::config::LoadScenarioFile(file);
  if (!sc.ok()) {
    if (sc.error().message.empty()) std::abort();  // refused without saying why
    return 0;
  }
  const std::string saved =
      fish::fuzz::WriteSibling(file, fish::config::ScenarioToYaml(sc.value()));
  auto again = fish::config::LoadScenarioFile(saved);
  if (!again.ok()) {
    std::fprintf(stderr, "a loaded scenario saved to YAML that does not load: %s\n",
                 again.error().message.c_str());
    std::abort();
  }
  return 0;
}
