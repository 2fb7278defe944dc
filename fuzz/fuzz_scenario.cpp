// libFuzzer harness of the scenario reader: any text is a Scenario or a UserError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "scenarios/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  tandem::fuzz::expect_user_error_or_success([&] { tandem::load_scenario_from_string(text, "fuzz.yaml"); });
  return 0;
}
