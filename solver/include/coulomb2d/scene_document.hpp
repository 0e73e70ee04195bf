#pragma once
// The scene reader (scene_file.hpp) in its two stages, for a caller that changes a parsed scene
// before it is read: a sweep or a continuation sets its parameter keys in the document of the
// base scene and reads the result with every rule of the reader (sweep/src/point.cpp), without
// writing the document back to text and parsing it again. parse_scene(text, name, overrides) is
// read_scene_document(parse_scene_document(text, name), name, overrides).
//
// This header includes toml++ (Debian's libtomlplusplus-dev); the other headers do not.
#include <toml++/toml.h>

#include <filesystem>
#include <string_view>

#include "coulomb2d/scene.hpp"
#include "coulomb2d/scene_file.hpp"

namespace coulomb2d {

/// Stage 1: the TOML document of a scene's text, with the reader's size limit and its lexer's
/// checks before toml++ parses it. Throws SceneError (keys "(file)", "(syntax)").
toml::table parse_scene_document(std::string_view toml_text, const std::filesystem::path& name);

/// Stage 2: the overrides applied, then the scene read and validated by every rule of the
/// reader. A node without a source position (one the caller set) is named without a line.
/// Throws SceneError.
Scene read_scene_document(toml::table document, const std::filesystem::path& name,
                          const SceneOverrides& overrides = {});

} // namespace coulomb2d
