"""ctypes declarations of the C API (friction_law/friction_law.h, ABI 2) and the loading of
libstatic_friction.so. The structures mirror the header field by field; NumPy dtypes are derived
from them, so arrays of results are the C arrays themselves."""
import ctypes
import os

import numpy as np

ABI_VERSION = 2
SONAME = f"libstatic_friction.so.{ABI_VERSION}"

c_double_p = ctypes.POINTER(ctypes.c_double)


class Interval(ctypes.Structure):
    _fields_ = [("min", ctypes.c_double), ("max", ctypes.c_double)]


class Description(ctypes.Structure):
    _fields_ = [("kind", ctypes.c_int), ("default_policy", ctypes.c_int),
                ("has_limiting_displacement", ctypes.c_int),
                ("p_n", Interval), ("R_a", Interval), ("E", Interval),
                ("p_n_regularisation", ctypes.c_double),
                ("p_n_unit", ctypes.c_char_p), ("R_a_unit", ctypes.c_char_p), ("E_unit", ctypes.c_char_p),
                ("tau_s_unit", ctypes.c_char_p), ("delta_l_unit", ctypes.c_char_p)]


class Evaluation(ctypes.Structure):
    _fields_ = [("mu_s", ctypes.c_double), ("tau_s", ctypes.c_double), ("delta_l", ctypes.c_double),
                ("dmu_dp", ctypes.c_double), ("dtau_dp", ctypes.c_double), ("ddelta_dp", ctypes.c_double),
                ("in_range", ctypes.c_int), ("status", ctypes.c_int)]


class Counters(ctypes.Structure):
    _fields_ = [("evaluations", ctypes.c_uint64), ("clamped", ctypes.c_uint64),
                ("extrapolated", ctypes.c_uint64), ("errors", ctypes.c_uint64)]


class Contact(ctypes.Structure):
    _fields_ = [("R_a", ctypes.c_double), ("E", ctypes.c_double), ("policy", ctypes.c_int),
                ("dynamic_ratio", ctypes.c_double), ("delta_min", ctypes.c_double)]


class SlipState(ctypes.Structure):
    _fields_ = [("elastic_slip", ctypes.c_double * 2), ("accumulated_slip", ctypes.c_double),
                ("dissipation", ctypes.c_double), ("sliding", ctypes.c_int)]


class StickSlipInput(ctypes.Structure):
    _fields_ = [("pressure", ctypes.c_double), ("slip_increment", ctypes.c_double * 2), ("open", ctypes.c_int)]


class StickSlipResult(ctypes.Structure):
    _fields_ = [("traction", ctypes.c_double * 2), ("dtau_dgamma", ctypes.c_double * 4),
                ("dtau_dp", ctypes.c_double * 2), ("plastic_slip", ctypes.c_double * 2),
                ("dissipation_increment", ctypes.c_double), ("mu_s", ctypes.c_double),
                ("traction_limit", ctypes.c_double), ("state", SlipState),
                ("branch", ctypes.c_int), ("law_status", ctypes.c_int)]


EVALUATION_DTYPE = np.dtype(Evaluation)
SLIP_STATE_DTYPE = np.dtype(SlipState)
STICK_SLIP_INPUT_DTYPE = np.dtype(StickSlipInput)
STICK_SLIP_RESULT_DTYPE = np.dtype(StickSlipResult)


def _candidates():
    explicit = os.environ.get("STATIC_FRICTION_LIBRARY")
    if explicit:
        return [explicit]
    bundled = os.path.join(os.path.dirname(os.path.abspath(__file__)), "_lib", SONAME)
    return [bundled, SONAME] if os.path.isfile(bundled) else [SONAME]


def _load():
    errors = []
    for path in _candidates():
        try:
            return ctypes.CDLL(path)
        except OSError as e:
            errors.append(str(e))
    raise ImportError("static_friction: cannot load the C library (" + "; ".join(errors) +
                      "); set STATIC_FRICTION_LIBRARY to the path of " + SONAME)


def _declare(lib):
    p = ctypes.POINTER
    signatures = {
        "friction_law_abi_version": (ctypes.c_int, []),
        "friction_law_status_name": (ctypes.c_char_p, [ctypes.c_int]),
        "friction_law_load_file": (ctypes.c_int, [ctypes.c_char_p, p(ctypes.c_void_p), ctypes.c_char_p, ctypes.c_size_t]),
        "friction_law_load_string": (ctypes.c_int, [ctypes.c_char_p, ctypes.c_size_t, ctypes.c_char_p,
                                                     p(ctypes.c_void_p), ctypes.c_char_p, ctypes.c_size_t]),
        "friction_law_free": (None, [ctypes.c_void_p]),
        "friction_law_describe": (ctypes.c_int, [ctypes.c_void_p, p(Description)]),
        "friction_law_name": (ctypes.c_int, [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_size_t]),
        "friction_law_evaluate": (ctypes.c_int, [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_double,
                                                 ctypes.c_int, p(Evaluation), p(Counters)]),
        "friction_law_evaluate_array": (ctypes.c_int, [ctypes.c_void_p, ctypes.c_size_t, c_double_p, c_double_p,
                                                       ctypes.c_size_t, c_double_p, ctypes.c_size_t, ctypes.c_int,
                                                       ctypes.c_void_p, p(Counters)]),
        "friction_law_contact_init": (None, [p(Contact), ctypes.c_double, ctypes.c_double]),
        "friction_law_stick_slip": (ctypes.c_int, [ctypes.c_void_p, ctypes.c_int, p(Contact), ctypes.c_void_p,
                                                   ctypes.c_void_p, ctypes.c_void_p, p(Counters)]),
        "friction_law_stick_slip_array": (ctypes.c_int, [ctypes.c_void_p, ctypes.c_int, p(Contact), ctypes.c_size_t,
                                                         ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p,
                                                         p(ctypes.c_int), p(Counters)]),
    }
    for name, (restype, argtypes) in signatures.items():
        function = getattr(lib, name)
        function.restype = restype
        function.argtypes = argtypes
    return lib


lib = _declare(_load())
if lib.friction_law_abi_version() != ABI_VERSION:
    raise ImportError(f"static_friction: the loaded library has C API ABI {lib.friction_law_abi_version()}, "
                      f"these bindings were written for ABI {ABI_VERSION}")


def status_name(status):
    return lib.friction_law_status_name(status).decode()
