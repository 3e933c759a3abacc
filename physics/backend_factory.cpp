// The backend registry: the one table of backends, their names and roles. Everything that names
// a backend (the --backend choices, the sandbox's menu and switch, bench, compare, the tests)
// asks this table instead of spelling the names out.
#include <stdexcept>

#include "backend.hpp"
#include "bullet/bullet_backend.hpp"
#include "bullet/plain_bullet_backend.hpp"
#include "custom/custom_backend.hpp"

namespace lahaut {

namespace {

struct BackendEntry {
  const char* name;
  // For a reference: the backend it is the untuned baseline of (bench and compare --with-plain
  // run it next to that one). Null for the backends offered to users.
  const char* reference_of;
  std::unique_ptr<Backend> (*make)();
};

template <class T>
std::unique_ptr<Backend> make() {
  return std::make_unique<T>();
}

// In the order users see them: the first is the default and sits left in the sandbox's split view.
constexpr BackendEntry kBackends[] = {
    {"custom", nullptr, make<CustomBackend>},
    {"bullet", nullptr, make<BulletBackend>},
    {"bullet-plain", "bullet", make<PlainBulletBackend>},  // Bullet used plainly: measurements only
};

const BackendEntry* find(std::string_view name) {
  for (const BackendEntry& e : kBackends)
    if (name == e.name) return &e;
  return nullptr;
}

std::string joined(const std::vector<std::string>& names, const char* last) {
  std::string s;
  for (size_t i = 0; i < names.size(); ++i)
    s += (i == 0 ? "" : i + 1 == names.size() ? last : ", ") + names[i];
  return s;
}

}  // namespace

std::vector<std::string> backend_names() {
  std::vector<std::string> names;
  for (const BackendEntry& e : kBackends)
    if (e.reference_of == nullptr) names.push_back(e.name);
  return names;
}

std::vector<std::string> reference_backend_names() {
  std::vector<std::string> names;
  for (const BackendEntry& e : kBackends)
    if (e.reference_of != nullptr) names.push_back(e.name);
  return names;
}

std::vector<std::string> all_backend_names() {
  std::vector<std::string> names;
  for (const BackendEntry& e : kBackends) names.push_back(e.name);
  return names;
}

std::string reference_of(std::string_view reference) {
  const BackendEntry* e = find(reference);
  return e != nullptr && e->reference_of != nullptr ? e->reference_of : "";
}

std::string other_backend(std::string_view name) {
  for (const std::string& n : backend_names())
    if (n != name) return n;
  return backend_names().front();
}

std::unique_ptr<Backend> make_backend(std::string_view name) {
  if (const BackendEntry* e = find(name)) return e->make();
  throw std::invalid_argument("unknown backend '" + std::string(name) + "' (expected " +
                              joined(backend_names(), " or ") + ")");
}

}  // namespace lahaut
