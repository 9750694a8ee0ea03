// ibrrt host port — scenes compiled into the tool, named `builtin:NAME` wherever a scene file is
// accepted. Each is stored as v1 scene text, so it goes through the same parser as a file.
#pragma once

#include <span>
#include <string_view>

namespace ibrrt::host {

struct BuiltinScene {
  const char* name;     // without the "builtin:" prefix
  const char* summary;  // one line, for --help
  const char* text;     // v1 scene text
};

std::span<const BuiltinScene> builtin_scenes();
// The scene called name (without "builtin:"), or nullptr.
const BuiltinScene* find_builtin_scene(std::string_view name);

}  // namespace ibrrt::host
