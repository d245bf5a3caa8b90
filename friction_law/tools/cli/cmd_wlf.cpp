// friction-law wlf: WLF time–temperature shift between a measurement temperature T0 and a use
// temperature T (thesis eq. 3.2–3.5). Temperatures in kelvin only, as in the library.
#include "cli/command.hpp"

#include "friction_law/model/wlf.hpp"

#include <optional>
#include <sstream>

namespace friction_law::cli {
namespace {

std::string kelvin(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v << " K";
  return out.str();
}

std::optional<model::WlfPreset> preset(const Arguments& a) {
  const std::string& name = a.text("material");
  if (name == "none") return std::nullopt;
  return model::wlf_preset(name);
}

void add_range_flag(Report& r, const std::string& key, const std::string& symbol, double t, bool inside, double tg) {
  r.add(key, inside, symbol + " within Tg < T < Tg + 100 K");
  if (!inside)
    r.add_warning(symbol + " = " + kelvin(t) + " is outside the WLF validity range Tg < T < Tg + 100 K = (" +
                  kelvin(tg) + ", " + kelvin(tg + 100.0) + "): the shift is an extrapolation");
}

Report compute(const Arguments& a) {
  const auto p = preset(a);
  if (!a.has("Tr") && !p) throw UsageError("option --Tr is required (or choose a --material preset)");
  const double tr = a.has("Tr") ? a.number("Tr") : p->reference_temperature;
  // Without --Tg: the preset's Tg, else Tg = Tr − 50 K, the thesis's definition of Tr (§3.2.1).
  const double tg = a.has("Tg") ? a.number("Tg") : (p ? p->glass_transition_temperature : tr - 50.0);
  const model::WlfConstants c{a.number("C1"), a.number("C2")};
  const double t = a.number("T"), t0 = a.number("T0");
  const model::WlfShift s = model::wlf_shift(t, t0, tr, tg, c);
  Report r;
  r.add("T", t, "K", "use temperature");
  r.add("T0", t0, "K", "measurement temperature");
  r.add("Tr", tr, "K", "WLF reference temperature");
  r.add("Tg", tg, "K", "glass transition temperature");
  r.add("log10_aT", s.log10_aT, "", "eq. 3.2 at T");
  r.add("log10_aT0", s.log10_aT0, "", "eq. 3.4 at T0");
  r.add("Q", s.q, "decades", "eq. 3.5, log10 aT - log10 aT0");
  r.add("shift_factor", s.shift_factor, "", "aT/aT0: times at T = shift_factor x times at T0");
  add_range_flag(r, "T_in_validity_range", "T", t, s.temperature_in_range, tg);
  add_range_flag(r, "T0_in_validity_range", "T0", t0, s.measurement_temperature_in_range, tg);
  return r;
}

} // namespace

int run_wlf(std::span<const std::string> args) {
  Arguments a("wlf", "WLF shift (thesis eq. 3.2-3.5) of relaxation times from T0 to T; all temperatures in K.\n"
                     "Presets from Table 3.1: pu80, pu90, pu95 (Shore A) give Tr and Tg.");
  a.add_number("T", "K", "use temperature", NumberRange::positive());
  a.add_number("T0", "K", "measurement temperature", NumberRange::positive());
  a.add_number("Tr", "K", "WLF reference temperature (default: from --material)", NumberRange::positive());
  a.add_number("Tg", "K", "glass transition temperature (default: preset, else Tr - 50 K)", NumberRange::positive());
  a.add_choice("material", "Table 3.1 preset for Tr and Tg", {"none", "pu80", "pu90", "pu95"}, "none");
  a.add_number("C1", "", "WLF constant C1", NumberRange::positive(), 8.86);
  a.add_number("C2", "K", "WLF constant C2", NumberRange::positive(), 101.5);
  return execute(a, args, compute);
}

} // namespace friction_law::cli
