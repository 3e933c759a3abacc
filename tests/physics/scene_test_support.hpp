// Helpers shared by the scene_*_test files: paths of the fixtures, the shipped assets and the
// docs, and a check that a call fails with a one-line SceneError holding given words.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <initializer_list>
#include <string>

#include "scene_error.hpp"
#include "scene_toml.hpp"

namespace lahaut::test {

inline std::filesystem::path scene_fixture(const std::string& name) {
  return std::filesystem::path(LAHAUT_TEST_DATA) / "scenes" / name;
}
inline std::filesystem::path scene_asset(const std::string& name) {
  return std::filesystem::path(LAHAUT_ASSET_DIR) / "scenes" / name;
}
inline std::filesystem::path docs_file(const std::string& name) {
  return (std::filesystem::path(LAHAUT_ASSET_DIR) / ".." / "docs" / name).lexically_normal();
}

// The SceneError message of f(), or a test failure when f() does not throw one.
template <class F>
std::string scene_error_of(F&& f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw something else than a SceneError: " << e.what();
    return {};
  }
  ADD_FAILURE() << "did not throw";
  return {};
}

inline ::testing::AssertionResult one_line_with(const std::string& message,
                                                std::initializer_list<std::string> words) {
  if (message.empty()) return ::testing::AssertionFailure() << "no message";
  if (message.find('\n') != std::string::npos)
    return ::testing::AssertionFailure() << "not one line: " << message;
  for (const auto& w : words)
    if (message.find(w) == std::string::npos)
      return ::testing::AssertionFailure() << "'" << w << "' missing from: " << message;
  return ::testing::AssertionSuccess() << message;
}

// A scene text loaded as if it were the file `source` (no file is read unless it extends one).
inline SceneSpec load_text(const std::string& text, const std::string& source = "test.toml") {
  return load_scene_string(text, source, std::filesystem::path(LAHAUT_TEST_DATA) / "scenes");
}

}  // namespace lahaut::test
