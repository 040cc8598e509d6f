#pragma once
// A scene file's one YAML document. yaml-cpp 0.7 (Debian 12) has two traps this avoids:
// YAML::LoadAll loops for ever, allocating, on a token it cannot place (a ',' at the top
// level: fixed upstream in 0.8.1), and YAML::Load silently ignores a second document.

#include <string>

#include <yaml-cpp/yaml.h>

namespace stokeslux {

// The file's document. Throws InputError "NAME:LINE:COLUMN: ..." for a syntax error, a
// second document, or text yaml-cpp cannot read as part of the first.
YAML::Node load_one_document(const std::string& text, const std::string& name);

}  // namespace stokeslux
