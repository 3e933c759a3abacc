// `lahaut canopy-shape NAME --out FILE.obj`: writes a built-in canopy shape (canopy_builtin_shapes:
// cloud, ellipsoid, box, heart) as an OBJ, for an artist to start their own shape from in Blender
// or any modeller; the file then goes back into a scene as `canopy.shape = "FILE.obj"`.
// assets/meshes/canopy/NAME.obj are this command's output (tests/app/canopy_cli_test.cpp).
#include <iostream>
#include <memory>
#include <string>

#include "commands/commands.hpp"
#include "commands/pending_file.hpp"
#include "physics/canopy_builtin_shapes.hpp"
#include "physics/scene_error.hpp"

namespace lahaut::cli {

void add_canopy_shape_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string name, out;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "canopy-shape", "write a built-in canopy shape (" + canopy_shapes::names_text() + ") as an OBJ to start your own from");
  cmd->add_option("name", opts->name, "the built-in shape: " + canopy_shapes::names_text())->required();
  cmd->add_option("--out", opts->out, "the OBJ file to write (FILE.obj)")->required();
  cmd->callback([opts, &exit_code] {
    if (!canopy_shapes::is_builtin(opts->name))
      throw SceneError("canopy-shape " + opts->name + ": not a built-in shape (" + canopy_shapes::names_text() + ")");
    const std::filesystem::path out{opts->out};
    if (out.extension() != ".obj")
      throw SceneError("canopy-shape --out " + opts->out + ": an OBJ file's name ends in .obj");
    const std::string text = canopy_shapes::obj_text(opts->name);  // before the file is opened
    PendingStream file(out);  // renamed onto --out once written: no partial file
    file.out() << text;
    file.commit();
    std::cout << "wrote " << opts->out << ": the built-in canopy shape " << opts->name << "\n";
    exit_code = kOk;
  });
}

}  // namespace lahaut::cli
