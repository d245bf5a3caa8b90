// The sweep configuration reader on arbitrary text: a configuration is either read, with axes
// whose counts and values are usable, or refused with InputError naming the key; any other
// exception (or a sanitizer report) is a finding (docs/reliability.md).
#include "fuzz_invariants.hpp"

#include "friction_law/fit/sweep_config.hpp"
#include "friction_law/model/input_error.hpp"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace friction_law;
  try {
    const fit::SweepConfig c = fit::parse_sweep_config(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
    for (const fit::LogAxis* a : {&c.pressure, &c.roughness, &c.modulus}) {
      fuzz::require(a->count >= 1 && a->count <= 1000, "axis counts in [1, 1000]");
      for (double v : a->values()) fuzz::require(std::isfinite(v) && v > 0.0, "axis values finite and > 0");
    }
    fuzz::require(c.surfaces_per_point >= 1 && c.task_count() >= 1, "at least one task");
  } catch (const InputError&) {
    // the documented failure
  }
  return 0;
}
