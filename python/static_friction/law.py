"""A loaded law file: evaluation at points and on arrays, the stick/slip update, table export.
Every call goes through the C API of libstatic_friction.so, so the numbers are the plugin's."""
import ctypes
import os
import tempfile

import numpy as np

from . import _capi
from .errors import FrictionLawError, check_points

POLICIES = {"default": -1, "clamp": 0, "extrapolate": 1, "error": 2}
KINDS = {0: "coulomb", 1: "power_law", 2: "table"}
BRANCHES = {0: "stick", 1: "slip", 2: "open"}
TABLE_HEADER = "p_n [Pa],R_a [m],E [Pa],mu_s [-],tau_s [Pa],delta_l [m],in_range"


def _policy_code(policy):
    if policy not in POLICIES:
        raise ValueError(f"policy = {policy!r}: valid are {', '.join(POLICIES)}")
    return POLICIES[policy]


def _doubles(name, values):
    array = np.ascontiguousarray(values, dtype=np.float64).ravel()
    if array.size == 0:
        raise ValueError(f"{name}: no values")
    return array


def _pointer(array):
    return array.ctypes.data_as(_capi.c_double_p)


def log_spaced(p_min, p_max, n):
    """The pressure grid of `static-friction table`: log-spaced through log10, ends exact."""
    if not (p_min > 0 and p_max >= p_min):
        raise ValueError(f"p_min = {p_min!r}, p_max = {p_max!r}: need 0 < p_min <= p_max")
    if n < 1 or int(n) != n:
        raise ValueError(f"n = {n!r}: expected a whole number >= 1")
    n = int(n)
    l0, l1 = np.log10(p_min), np.log10(p_max)
    grid = [p_min] + [10.0 ** (l0 + (l1 - l0) * i / (n - 1)) for i in range(1, n)]
    if n > 1:
        grid[-1] = p_max
    return np.array(grid, dtype=np.float64)


class Law:
    """A law file loaded by friction_law_load_file / friction_law_load_string.
    Immutable; may be shared by threads."""

    def __init__(self, path=None, *, text=None, origin=None):
        if (path is None) == (text is None):
            raise ValueError("give a law file path or text=, not both")
        handle = ctypes.c_void_p()
        error = ctypes.create_string_buffer(1024)
        if path is not None:
            status = _capi.lib.friction_law_load_file(os.fsencode(path), ctypes.byref(handle), error, len(error))
        else:
            data = text.encode()
            status = _capi.lib.friction_law_load_string(data, len(data), origin.encode() if origin else None,
                                                        ctypes.byref(handle), error, len(error))
        if status != 0:
            raise FrictionLawError(status, error.value.decode(errors="replace"))
        self._handle = handle
        self._free = _capi.lib.friction_law_free  # kept, so that freeing works at interpreter exit
        self.counters = _capi.Counters()

    def __del__(self):
        handle = getattr(self, "_handle", None)
        if handle:
            self._free(handle)
            self._handle = None

    @property
    def name(self):
        size = _capi.lib.friction_law_name(self._handle, None, 0)
        buffer = ctypes.create_string_buffer(size + 1)
        _capi.lib.friction_law_name(self._handle, buffer, len(buffer))
        return buffer.value.decode()

    def describe(self):
        """Kind, default policy and the validity box, in SI units."""
        d = _capi.Description()
        _capi.lib.friction_law_describe(self._handle, ctypes.byref(d))
        policy_names = {code: name for name, code in POLICIES.items()}
        return {"kind": KINDS[d.kind], "default_policy": policy_names[d.default_policy],
                "has_limiting_displacement": bool(d.has_limiting_displacement),
                "p_n": (d.p_n.min, d.p_n.max), "R_a": (d.R_a.min, d.R_a.max), "E": (d.E.min, d.E.max),
                "p_n_regularisation": d.p_n_regularisation}

    def evaluate(self, p_n, R_a, E, policy="default", check=True):
        """mu_s, tau_s, delta_l and their p_n-derivatives at every p_n; R_a and E are one value or
        one per point. Returns a NumPy structured array with the fields of friction_law_evaluation
        (mu_s, tau_s, delta_l, dmu_dp, dtau_dp, ddelta_dp, in_range, status). One point goes through
        friction_law_evaluate (the scalar path, bit for bit with `static-friction eval`); several go
        through friction_law_evaluate_array, whose SIMD batch (one R_a and E for all) is within
        1e-14 of the scalar path (friction_law.h). With check=True a point that failed (status < 0)
        raises FrictionLawError."""
        return self._evaluate(p_n, R_a, E, policy, check, one_by_one=False)

    def _evaluate(self, p_n, R_a, E, policy, check, one_by_one):
        p, ra, e = _doubles("p_n", p_n), _doubles("R_a", R_a), _doubles("E", E)
        for name, values in (("R_a", ra), ("E", e)):
            if values.size not in (1, p.size):
                raise ValueError(f"{name}: {values.size} values for {p.size} pressures (give 1 or {p.size})")
        out = np.zeros(p.size, dtype=_capi.EVALUATION_DTYPE)
        if one_by_one or p.size == 1:
            function = "friction_law_evaluate"
            status = self._evaluate_each(p, ra, e, _policy_code(policy), out)
        else:
            function = "friction_law_evaluate_array"
            status = _capi.lib.friction_law_evaluate_array(self._handle, p.size, _pointer(p), _pointer(ra), ra.size,
                                                           _pointer(e), e.size, _policy_code(policy),
                                                           out.ctypes.data, ctypes.byref(self.counters))
        if status == -4:
            raise FrictionLawError(status, f"{function}: invalid argument")
        if check:
            check_points(function, out["status"],
                         lambda i: f"p_n = {p[i]!r} Pa, R_a = {ra[min(i, ra.size - 1)]!r} m, "
                                   f"E = {e[min(i, e.size - 1)]!r} Pa")
        return out

    def _evaluate_each(self, p, ra, e, policy_code, out):
        """friction_law_evaluate at each point into out[i]; -4 (invalid argument) or 0."""
        target = ctypes.POINTER(_capi.Evaluation)
        for i in range(p.size):
            status = _capi.lib.friction_law_evaluate(
                self._handle, p[i], ra[min(i, ra.size - 1)], e[min(i, e.size - 1)], policy_code,
                ctypes.cast(out.ctypes.data + i * out.itemsize, target), ctypes.byref(self.counters))
            if status == -4:
                return status
        return 0

    def stick_slip(self, pressure, slip_increment, start=None, *, R_a, E, policy="default",
                   dynamic_ratio=1.0, delta_min=1e-9, open=None, check=True):
        """One stick/slip increment at n points (friction_law_stick_slip for one point,
        friction_law_stick_slip_array for several; NFDIR = 2 if
        slip_increment has two columns, else 1). `start` is the accepted state of each point
        (initial_state(n) for a fresh contact, else the previous result's "state" field). Returns
        a structured array with the fields of friction_law_stick_slip_result."""
        p = _doubles("pressure", pressure)
        slips = np.asarray(slip_increment, dtype=np.float64).reshape(p.size, -1)
        directions = slips.shape[1]
        if directions not in (1, 2):
            raise ValueError(f"slip_increment: {directions} columns, expected 1 or 2 slip directions")
        inputs = np.zeros(p.size, dtype=_capi.STICK_SLIP_INPUT_DTYPE)
        inputs["pressure"] = p
        inputs["slip_increment"][:, :directions] = slips
        if open is not None:
            inputs["open"] = np.broadcast_to(np.asarray(open, dtype=bool), p.shape)
        start = initial_state(p.size) if start is None else np.ascontiguousarray(start, dtype=_capi.SLIP_STATE_DTYPE)
        if start.size != p.size:
            raise ValueError(f"start: {start.size} states for {p.size} points")
        contact = _capi.Contact()
        _capi.lib.friction_law_contact_init(ctypes.byref(contact), R_a, E)
        contact.policy, contact.dynamic_ratio, contact.delta_min = _policy_code(policy), dynamic_ratio, delta_min
        out = np.zeros(p.size, dtype=_capi.STICK_SLIP_RESULT_DTYPE)
        statuses = np.zeros(p.size, dtype=np.intc)
        if p.size == 1:  # the scalar call, bit for bit with the C API's friction_law_stick_slip
            statuses[0] = _capi.lib.friction_law_stick_slip(self._handle, directions, ctypes.byref(contact),
                                                            inputs.ctypes.data, start.ctypes.data, out.ctypes.data,
                                                            ctypes.byref(self.counters))
            status = statuses[0]
        else:
            status = _capi.lib.friction_law_stick_slip_array(
                self._handle, directions, ctypes.byref(contact), p.size, inputs.ctypes.data, start.ctypes.data,
                out.ctypes.data, statuses.ctypes.data_as(ctypes.POINTER(ctypes.c_int)), ctypes.byref(self.counters))
        if status == -4:
            raise FrictionLawError(status, "friction_law_stick_slip_array: invalid argument (contact settings "
                                           f"R_a = {R_a!r}, E = {E!r}, dynamic_ratio = {dynamic_ratio!r}, "
                                           f"delta_min = {delta_min!r})")
        if check:
            check_points("friction_law_stick_slip_array", statuses,
                         lambda i: f"pressure = {p[i]!r} Pa, slip increment = {list(slips[i])!r} m")
        return out

    def table(self, p_min, p_max, n, R_a=None, E=None, policy="default"):
        """The table of `static-friction table`: the law on a log-spaced pressure grid at one R_a
        and E (default: the geometric centre of the validity box). Returns a dict of arrays."""
        box = self.describe()
        centre = lambda interval: interval[0] if interval[0] == interval[1] else np.sqrt(interval[0]) * np.sqrt(interval[1])
        R_a = centre(box["R_a"]) if R_a is None else float(R_a)
        E = centre(box["E"]) if E is None else float(E)
        p = log_spaced(p_min, p_max, n)
        values = self._evaluate(p, R_a, E, policy, check=True, one_by_one=True)  # as the CLI: point by point
        return {"p_n": p, "R_a": np.full(p.size, R_a), "E": np.full(p.size, E), "mu_s": values["mu_s"],
                "tau_s": values["tau_s"], "delta_l": values["delta_l"], "in_range": values["in_range"].astype(bool)}


def initial_state(n):
    """n fresh slip states (no elastic slip, nothing accumulated, sticking)."""
    return np.zeros(n, dtype=_capi.SLIP_STATE_DTYPE)


def write_table_csv(path, table):
    """Writes a table() as the CSV of `static-friction table` (same columns, shortest round-trip
    numbers), through a temporary file renamed into place."""
    rows = [TABLE_HEADER]
    for i in range(table["p_n"].size):
        numbers = [repr(float(table[k][i])) for k in ("p_n", "R_a", "E", "mu_s", "tau_s", "delta_l")]
        rows.append(",".join(numbers + ["1" if table["in_range"][i] else "0"]))
    directory = os.path.dirname(os.path.abspath(path))
    descriptor, temporary = tempfile.mkstemp(dir=directory, prefix=".table-", suffix=".csv")
    try:
        with os.fdopen(descriptor, "w") as f:
            f.write("\n".join(rows) + "\n")
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise
