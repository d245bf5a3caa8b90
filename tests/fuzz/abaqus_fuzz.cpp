// The Abaqus entry points FRIC, FRIC_COEF and VFRICTION with solver arguments from the fuzzer
// (PROPS, pressure, slip increment, STATEV, normal force, area, stick force): every value they
// write is finite; FRIC either writes a finite update or only lowers PNEWDT; VFRICTION's force
// opposes the slip and never exceeds the stick force (docs/reliability.md).
#include "fuzz_inputs.hpp"
#include "fuzz_invariants.hpp"

#include "friction_law/abaqus_fric.h"

#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

// PROPS: R_a, E, policy, mu_d/mu_s, delta_min, each mostly valid and sometimes anything.
std::vector<double> any_props(FuzzedDataProvider& in, int& nprops) {
  nprops = in.ConsumeIntegralInRange<int>(2, 5);
  std::vector<double> props(5);
  props[0] = fuzz::physical(in, 5e-7);
  props[1] = fuzz::physical(in, 1e7);
  props[2] =
      in.ConsumeIntegralInRange<int>(0, 7) == 0 ? fuzz::any_double(in, 1.0) : in.ConsumeIntegralInRange<int>(0, 2);
  props[3] = in.ConsumeBool() ? in.ConsumeProbability<double>() : fuzz::any_double(in, 0.5);
  props[4] = fuzz::physical(in, 1e-9);
  return props;
}

struct Fric {
  double tau[2], ddtddg[4], ddtddp[2], dslip[2], sed, sfd, ddtddt[2], pnewdt, statev[5];
  double dgam[2], press;
};

void fuzz_fric(FuzzedDataProvider& in) {
  int nprops = 0;
  const std::vector<double> props = any_props(in, nprops);
  const int nfdir = in.ConsumeIntegralInRange<int>(0, 3), nstatv = in.ConsumeIntegralInRange<int>(0, 5);
  int lm = in.ConsumeIntegralInRange<int>(0, 2);
  Fric f;
  std::memset(&f, 0x5A, sizeof f);
  f.pnewdt = 1.0;
  for (double& s : f.statev) s = fuzz::physical(in, 1e-7) * (in.ConsumeBool() ? 1 : -1);
  f.statev[nfdir >= 1 && nfdir <= 2 ? nfdir : 1] = in.ConsumeBool() ? 1.0 : 0.0; // the sliding flag
  for (double& g : f.dgam) g = fuzz::physical(in, 1e-7) * (in.ConsumeBool() ? 1 : -1);
  f.press = fuzz::physical(in, 1e5);
  const Fric before = f;
  const int lm_before = lm;
  const double zero[8] = {};
  const int one = 1, three = 3;
  const char name[80] = {};
  fric_(&lm, f.tau, f.ddtddg, f.ddtddp, f.dslip, &f.sed, &f.sfd, f.ddtddt, &f.pnewdt, f.statev, f.dgam, zero, &f.press,
        zero, zero, zero, &one, &one, zero, zero, &one, name, name, name, &one, &one, &one, zero, zero, zero, zero,
        zero, &nfdir, &three, &one, &nstatv, zero, props.data(), &nprops, 80, 80, 80);
  if (f.pnewdt != 1.0) { // the error path: PNEWDT lowered, nothing else written
    fuzz::require(f.pnewdt == 0.5, "FRIC: the cut-back request sets PNEWDT = 0.5");
    Fric expected = f;
    expected.pnewdt = 1.0;
    fuzz::require(std::memcmp(&expected, &before, sizeof f) == 0 && lm == lm_before,
                  "FRIC: an error writes nothing but PNEWDT");
    return;
  }
  if (lm_before == 2) return; // open contact: nothing written
  fuzz::require(lm == 0, "FRIC: an update sets LM = 0");
  const int n = nfdir;
  bool finite = std::isfinite(f.sed) && std::isfinite(f.sfd);
  for (int i = 0; i < n; ++i) finite = finite && fuzz::all_finite({f.tau[i], f.ddtddp[i], f.dslip[i]});
  for (int i = 0; i < n * n; ++i) finite = finite && std::isfinite(f.ddtddg[i]);
  for (int i = 0; i < n + 3; ++i) finite = finite && std::isfinite(f.statev[i]);
  fuzz::require(finite, "FRIC: every written value is finite");
  fuzz::require(f.sfd >= 0.0 && f.sed >= 0.0, "FRIC: SFD >= 0 and SED >= 0");
}

void fuzz_fric_coef(FuzzedDataProvider& in) {
  int nprops = 0;
  const std::vector<double> props = any_props(in, nprops);
  const int nblock = in.ConsumeIntegralInRange<int>(1, 8);
  std::vector<double> pressure(static_cast<std::size_t>(nblock)), fcoef(pressure.size(), NAN),
      deriv(3 * pressure.size(), NAN);
  for (double& p : pressure) p = fuzz::physical(in, 1e5);
  const int zero_i = 0;
  const double zero[16] = {};
  const char name[80] = {};
  fric_coef_(fcoef.data(), deriv.data(), &nblock, &nprops, &zero_i, &zero_i, &zero_i, zero, name, name, name,
             props.data(), zero, pressure.data(), zero, zero, 80, 80, 80);
  for (double v : fcoef) fuzz::require(std::isfinite(v) && v >= 0.0, "FRIC_COEF: fCoef finite and >= 0");
  for (double v : deriv) fuzz::require(std::isfinite(v), "FRIC_COEF: fCoefDeriv finite");
}

void fuzz_vfriction(FuzzedDataProvider& in) {
  int nprops = 0;
  const std::vector<double> props = any_props(in, nprops);
  const int nblock = in.ConsumeIntegralInRange<int>(1, 8), nfricdir = in.ConsumeIntegralInRange<int>(1, 2);
  const std::size_t nb = static_cast<std::size_t>(nblock);
  std::vector<double> fnormal(nb), area(nb), stick(nb), ft(2 * nb, NAN);
  for (std::size_t k = 0; k < nb; ++k) {
    area[k] = fuzz::physical(in, 1e-6);
    fnormal[k] = fuzz::physical(in, 1e-1) * (in.ConsumeIntegralInRange<int>(0, 9) == 0 ? -1 : 1);
    stick[k] = fuzz::physical(in, 1e-2);
  }
  const int zero_i[64] = {};
  const double zero[64] = {};
  const char name[80] = {};
  vfriction_(ft.data(), nullptr, &nblock, &nblock, zero_i, zero_i, zero_i, zero_i, &nfricdir, &nfricdir, zero_i,
             &nprops, zero_i, zero_i, zero_i, zero, name, name, name, zero_i, zero_i, props.data(), zero, stick.data(),
             zero, fnormal.data(), area.data(), zero, zero, zero, zero, zero, zero, zero, zero, zero, zero, zero, zero,
             80, 80, 80);
  for (std::size_t k = 0; k < nb; ++k) {
    const double f = ft[k * static_cast<std::size_t>(nfricdir)];
    fuzz::require(std::isfinite(f) && f <= 0.0, "VFRICTION: fTangential(1) finite and opposing the slip");
    fuzz::require(!(stick[k] >= 0.0) || -f <= stick[k], "VFRICTION: the force never exceeds the stick force");
    if (nfricdir == 2) fuzz::require(ft[2 * k + 1] == 0.0, "VFRICTION: fTangential(2) = 0");
  }
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // mu_s = 2 beyond the box (clamp): tau_s * area exceeds the normal force, so it can overflow.
  setenv("FRICTION_LAW_FILE", FUZZ_DATA_DIR "/abaqus_law.json", 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  switch (in.ConsumeIntegralInRange<int>(0, 2)) {
  case 0: fuzz_fric(in); break;
  case 1: fuzz_fric_coef(in); break;
  default: fuzz_vfriction(in); break;
  }
  return 0;
}
