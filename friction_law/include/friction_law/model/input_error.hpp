#pragma once
// The model's code includes the error vocabulary under this path; it lives in its own target,
// friction_law_errors (friction_law/errors/input_error.hpp).
#include "friction_law/errors/input_error.hpp"
