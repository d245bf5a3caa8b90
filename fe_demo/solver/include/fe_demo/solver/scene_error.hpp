#pragma once
#include <stdexcept>

namespace fe_demo::solver {

// Thrown for a scene file that cannot be used; the message names the key (or line) and the value.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace fe_demo::solver
