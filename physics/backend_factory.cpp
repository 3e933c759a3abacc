#include <stdexcept>

#include "backend.hpp"
#include "bullet/bullet_backend.hpp"
#include "bullet/plain_bullet_backend.hpp"
#include "custom/custom_backend.hpp"

namespace lahaut {

std::vector<std::string> backend_names() { return {"custom", "bullet"}; }

std::unique_ptr<Backend> make_backend(std::string_view name) {
  if (name == "custom") return std::make_unique<CustomBackend>();
  if (name == "bullet") return std::make_unique<BulletBackend>();
  // The untuned reference for benchmarks only: not in backend_names().
  if (name == "bullet-plain") return std::make_unique<PlainBulletBackend>();
  throw std::invalid_argument("unknown backend '" + std::string(name) + "' (expected custom or bullet)");
}

}  // namespace lahaut
