#include "armada/scene/yaml_reader.hpp"

#include <algorithm>
#include <filesystem>

#include "armada/scene/scene_loader.hpp"

namespace armada {
namespace fs = std::filesystem;

YAML::Node load_yaml(const std::string& path) {
  if (!fs::is_regular_file(path)) throw Error(path, "", "no such file");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw Error(path, "YAML",
                "malformed at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

std::string resolve_config_file(const std::string& name_or_path, const std::string& folder,
                                const std::string& what) {
  if (name_or_path.find('/') != std::string::npos || fs::exists(name_or_path) ||
      (name_or_path.size() > 5 && name_or_path.substr(name_or_path.size() - 5) == ".yaml"))
    return name_or_path;
  const fs::path dir = fs::path(config_dir()) / folder;
  const fs::path path = dir / (name_or_path + ".yaml");
  if (fs::is_regular_file(path)) return path.string();
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw Error(name_or_path, what,
              "unknown name: no file config/" + folder + "/" + name_or_path +
                  ".yaml (shipped: " + known + ")");
}

}  // namespace armada
