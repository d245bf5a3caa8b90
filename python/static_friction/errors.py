"""The exception the bindings raise: the C API's message and status code."""
from . import _capi


class FrictionLawError(Exception):
    """A failed C API call. `status` is the C API code (FRICTION_LAW_* < 0), `status_name` its name."""

    def __init__(self, status, message):
        super().__init__(message)
        self.status = status
        self.status_name = _capi.status_name(status)


def check_points(function, statuses, describe_point):
    """Raises for the first point whose status is negative, naming the point and the status."""
    failed = (statuses < 0).nonzero()[0]
    if failed.size:
        i = int(failed[0])
        status = int(statuses[i])
        raise FrictionLawError(status, f"{function}: {_capi.status_name(status)} at point {i} "
                                       f"({describe_point(i)}); {failed.size} of {statuses.size} points failed")
