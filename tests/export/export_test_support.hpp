// What the export tests share: running `lahaut` and the clients that read its files (node, blender)
// from an argument vector (posix_spawnp: no shell), finding a tool on PATH, a fresh directory per
// test, `lahaut step --json` at a time, and reading an export back with Debian's tinygltf.
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <tiny_gltf.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace lahaut::test {

struct ToolRun {
  int exit_code = -1;  // -1: killed or not started
  std::string out, err;
};

inline std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// argv[0] is looked up on PATH unless it holds a '/'.
inline ToolRun run_program(const std::vector<std::string>& argv, const std::filesystem::path& cwd) {
  static int counter = 0;
  const auto tmp = std::filesystem::temp_directory_path();
  const std::string stem = "lahaut_export_" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
  const std::filesystem::path out = tmp / (stem + ".out"), err = tmp / (stem + ".err");
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addchdir_np(&fa, cwd.c_str());
  std::vector<std::string> args = argv;
  std::vector<char*> cargs;
  for (std::string& a : args) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  pid_t pid = -1;
  ToolRun r;
  if (posix_spawnp(&pid, cargs[0], &fa, nullptr, cargs.data(), environ) == 0) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  posix_spawn_file_actions_destroy(&fa);
  r.out = read_all(out);
  r.err = read_all(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

inline ToolRun run_lahaut(std::vector<std::string> args, const std::filesystem::path& cwd) {
  args.insert(args.begin(), LAHAUT_EXE);
  return run_program(args, cwd);
}

inline bool on_path(const std::string& tool) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "");
  for (std::string d; std::getline(dirs, d, ':');)
    if (!d.empty() && ::access((std::filesystem::path(d) / tool).c_str(), X_OK) == 0) return true;
  return false;
}

inline std::filesystem::path fresh_dir(const std::string& label) {
  const auto d = std::filesystem::temp_directory_path() / ("lahaut_export_" + std::to_string(::getpid()) + "_" + label);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// `lahaut step --json --balloon-positions` of the scene options at `seconds`.
inline nlohmann::json step_at(const std::vector<std::string>& scene, double seconds, const std::filesystem::path& cwd) {
  std::vector<std::string> args = {"step", "--json", "--balloon-positions", "--seconds", std::to_string(seconds)};
  args.insert(args.end(), scene.begin(), scene.end());
  const ToolRun r = run_lahaut(args, cwd);
  if (r.exit_code != 0) return {};
  return nlohmann::json::parse(r.out);
}

inline bool load_gltf(const std::filesystem::path& file, tinygltf::Model& model, std::string& why) {
  tinygltf::TinyGLTF io;
  std::string warn;
  const bool ok = file.extension() == ".glb" ? io.LoadBinaryFromFile(&model, &why, &warn, file.string())
                                             : io.LoadASCIIFromFile(&model, &why, &warn, file.string());
  why += warn;
  return ok;
}

// The float values of an accessor (tightly packed, as the exporter writes them).
inline std::vector<float> floats(const tinygltf::Model& m, int accessor) {
  const tinygltf::Accessor& a = m.accessors[static_cast<size_t>(accessor)];
  const tinygltf::BufferView& v = m.bufferViews[static_cast<size_t>(a.bufferView)];
  const size_t n = a.count * static_cast<size_t>(tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type)));
  const auto* p = reinterpret_cast<const float*>(m.buffers[static_cast<size_t>(v.buffer)].data.data() + v.byteOffset +
                                                 a.byteOffset);
  return std::vector<float>(p, p + n);
}

inline int node_named(const tinygltf::Model& m, const std::string& name) {
  for (size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes[i].name == name) return static_cast<int>(i);
  return -1;
}

// The output accessor of the "flight" animation's channel on node/path, or -1.
inline int channel_output(const tinygltf::Model& m, int node, const std::string& path, int* input = nullptr) {
  for (const tinygltf::Animation& a : m.animations)
    for (const tinygltf::AnimationChannel& c : a.channels)
      if (c.target_node == node && c.target_path == path) {
        if (input != nullptr) *input = a.samplers[static_cast<size_t>(c.sampler)].input;
        return a.samplers[static_cast<size_t>(c.sampler)].output;
      }
  return -1;
}

}  // namespace lahaut::test
