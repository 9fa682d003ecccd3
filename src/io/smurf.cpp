// SMURF files: YAML with `modelname` and a `files:` list. For spindle a SMURF model is the URDF
// plus the submechanism file it names; the other annotation files (motors, sensors, ...) are
// ignored.

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "spindle/error.hpp"
#include "spindle/io/submechanism_file.hpp"

namespace spindle {
namespace {

namespace fs = std::filesystem;

bool endsWithIgnoringCase(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  return std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(), [](char a, char b) {
    return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
  });
}

bool isYamlName(const std::string& s) { return endsWithIgnoringCase(s, ".yml") || endsWithIgnoringCase(s, ".yaml"); }

std::string lineElement(const YAML::Mark& mark) {
  return mark.is_null() ? std::string() : "line " + std::to_string(mark.line + 1);
}

/// Parses YAML text; a syntax error is a ParseError naming `path`.
YAML::Node parseYamlText(const std::string& text, const std::string& path) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ParseError(path, lineElement(e.mark), "malformed YAML: " + e.msg);
  }
}

/// Reads and parses a YAML file; every failure is a ParseError naming `path`.
YAML::Node loadYamlFile(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw ParseError(path, "", "file not found");
  if (fs::is_directory(path, ec)) throw ParseError(path, "", "is a directory, not a YAML file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, "", "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseYamlText(text.str(), path);
}

std::string resolveRelativeTo(const std::string& smurf_path, const std::string& entry) {
  const fs::path target(entry);
  if (target.is_absolute()) return target.lexically_normal().string();
  return (fs::path(smurf_path).parent_path() / target).lexically_normal().string();
}

/// Phobos lists many annotation YAML files (motors, sensors, ...); the submechanism file is the
/// one with a top-level `submechanisms` key, not a fixed name.
bool hasSubmechanismsKey(const std::string& yaml_path) {
  const YAML::Node root = loadYamlFile(yaml_path);
  return root.IsMap() && root["submechanisms"].IsDefined();
}

/// The `files:` entries, resolved relative to the SMURF file.
std::vector<std::string> listedFiles(const YAML::Node& root, const std::string& path) {
  const YAML::Node files = root["files"];
  if (!files.IsDefined()) throw ParseError(path, "top level", "missing key 'files'");
  if (!files.IsSequence()) throw ParseError(path, lineElement(files.Mark()), "'files' must be a list of file names");
  std::vector<std::string> out;
  for (const YAML::Node& entry : files) {
    if (!entry.IsScalar() || entry.Scalar().empty()) {
      throw ParseError(path, lineElement(entry.Mark()), "an entry of 'files' is not a file name");
    }
    out.push_back(resolveRelativeTo(path, entry.Scalar()));
  }
  return out;
}

SmurfFile readSmurf(const YAML::Node& root, const std::string& path) {
  if (!root.IsMap()) throw ParseError(path, "top level", "a SMURF file must be a map with 'modelname' and 'files'");
  SmurfFile smurf;
  smurf.path = path;
  const YAML::Node name = root["modelname"];
  if (name.IsDefined() && name.IsScalar()) smurf.model_name = name.Scalar();

  std::error_code ec;
  for (const std::string& file : listedFiles(root, path)) {
    const bool candidate = (smurf.urdf.empty() && endsWithIgnoringCase(file, ".urdf")) ||
                           (smurf.submechanisms.empty() && isYamlName(file));
    if (!candidate) continue;
    if (!fs::exists(file, ec)) throw ParseError(path, "files", "listed file '" + file + "' was not found");
    if (endsWithIgnoringCase(file, ".urdf")) {
      smurf.urdf = file;
    } else if (hasSubmechanismsKey(file)) {
      smurf.submechanisms = file;
    }
  }
  if (smurf.urdf.empty()) throw ParseError(path, "files", "SMURF names no URDF (no entry ends in .urdf)");
  if (smurf.submechanisms.empty()) {
    throw ParseError(path, "files", "SMURF names no submechanism file (no listed YAML file has a 'submechanisms' key)");
  }
  return smurf;
}

SmurfFile readSmurfChecked(const YAML::Node& root, const std::string& path) {
  try {
    return readSmurf(root, path);
  } catch (const YAML::Exception& e) {
    // Safety net: the reader checks node kinds, but no yaml-cpp exception may leave the library.
    throw ParseError(path, lineElement(e.mark), "unexpected YAML structure: " + e.msg);
  }
}

}  // namespace

SmurfFile loadSmurf(const std::string& path) { return readSmurfChecked(loadYamlFile(path), path); }

SmurfFile parseSmurfYaml(const std::string& yaml, const std::string& path) {
  return readSmurfChecked(parseYamlText(yaml, path), path);
}

}  // namespace spindle
