// `flumelab gui ...`: starts flumelab-gui (built beside this program), which links the window
// system's OpenGL instead of this program's headless OSMesa.
#include "app/commands/commands.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>

namespace flumelab {

int gui_command(const std::vector<std::string>& arguments) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  const fs::path program = (error ? fs::path(".") : self.parent_path()) / "flumelab-gui";
  if (!fs::exists(program)) {
    std::cerr << "flumelab gui: this build has no GUI (" << program.string()
              << " is missing; it needs Debian's libglfw3-dev and libimgui-dev at configure time). The headless "
                 "commands work without it: `flumelab run PRESET --render`, `flumelab render RUN_DIR`.\n";
    return 2;
  }
  std::vector<std::string> words = {program.string()};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  execv(program.c_str(), argv.data());
  std::cerr << "flumelab gui: cannot start " << program.string() << ": " << std::strerror(errno) << "\n";
  return 1;
}

}  // namespace flumelab
