// SceneError: bad scene input. Its message is one line that names where (file, key) and why.
#pragma once

#include <stdexcept>
#include <string>

namespace lahaut {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace lahaut
