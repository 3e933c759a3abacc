// AssetError: what the asset library throws for a file a user can fix (a mesh or image that is
// missing, cannot be parsed or decoded, a picture that cannot be written). One line, names the file.
// The renderer's RenderError is a separate type for GL failures; callers that load assets catch both.
#pragma once

#include <stdexcept>

namespace lahaut::assets {

class AssetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace lahaut::assets
