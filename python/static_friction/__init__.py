"""static_friction: the static friction law of rubber-metal contact (Deladi 2006, ch. 7) from
Python, through the C API of libstatic_friction.so (docs/plugin-guide.md, "Python").

    import static_friction as sf
    law = sf.Law(sf.laws_dir() + "/deladi2006_mu.json")
    law.evaluate([1e5, 2e5], R_a=0.3e-6, E=13.56e6)["mu_s"]
"""
import os

from ._capi import ABI_VERSION, status_name
from .errors import FrictionLawError
from .law import POLICIES, BRANCHES, Law, initial_state, log_spaced, write_table_csv

__all__ = ["ABI_VERSION", "BRANCHES", "FrictionLawError", "Law", "POLICIES", "initial_state", "laws_dir",
           "log_spaced", "status_name", "write_table_csv"]


def laws_dir():
    """The shipped law files: $STATIC_FRICTION_LAWS_DIR, else the copy installed with the bindings,
    else the Debian package's /usr/share/static_friction/laws."""
    explicit = os.environ.get("STATIC_FRICTION_LAWS_DIR")
    if explicit:
        return explicit
    here = os.path.dirname(os.path.abspath(__file__))
    for candidate in (os.path.join(here, "_laws"), "/usr/share/static_friction/laws"):
        if os.path.isdir(candidate):
            return candidate
    raise FileNotFoundError("static_friction: no law directory found; set STATIC_FRICTION_LAWS_DIR")
