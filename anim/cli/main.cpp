// taskanim: the command-line front end of TaskAnim.

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "anim/cli/commands.hpp"

namespace {

void printUsage(std::FILE* out) {
  std::fprintf(out,
               "TaskAnim %s: task-level animation and ergonomics of people and robots\n\n"
               "usage: taskanim <command> [arguments]    taskanim <command> --help\n\ncommands:\n",
               TASKANIM_VERSION);
  for (const auto& c : taskanim::cli::commands()) std::fprintf(out, "  %-10s %s\n", c.name, c.summary);
  std::fprintf(out,
               "\noptions:\n  --help     this text\n  --version  print the version\n"
               "  --package-path DIR   (any command, repeatable) where package:// mesh names are looked for,\n"
               "                       before ROS_PACKAGE_PATH (docs/formats.md)\n");
}

// Takes every --package-path DIR out of the arguments and puts the folders in front of
// ROS_PACKAGE_PATH, which every URDF reader of the process consults (PackagePath). Returns
// false after printing a usage error.
bool takePackagePath(std::vector<std::string>& args, const char* command) {
  std::string roots;
  for (std::size_t i = 0; i < args.size();) {
    std::string dir;
    if (args[i] == "--package-path") {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr, "taskanim %s: --package-path needs a folder\n", command);
        return false;
      }
      dir = args[i + 1];
      args.erase(args.begin() + static_cast<long>(i), args.begin() + static_cast<long>(i) + 2);
    } else if (args[i].rfind("--package-path=", 0) == 0) {
      dir = args[i].substr(15);
      args.erase(args.begin() + static_cast<long>(i));
    } else {
      ++i;
      continue;
    }
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
      std::fprintf(stderr, "taskanim %s: --package-path '%s' is not a folder\n", command, dir.c_str());
      return false;
    }
    roots += (roots.empty() ? "" : ":") + dir;
  }
  if (roots.empty()) return true;
  const char* env = std::getenv("ROS_PACKAGE_PATH");
  if (env && *env) roots += std::string(":") + env;
  setenv("ROS_PACKAGE_PATH", roots.c_str(), 1);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    printUsage(stderr);
    return 2;
  }
  const std::string first = argv[1];
  if (first == "--help" || first == "-h" || first == "help") {
    printUsage(stdout);
    return 0;
  }
  if (first == "--version") {
    std::printf("taskanim %s\n", TASKANIM_VERSION);
    return 0;
  }
  for (const auto& c : taskanim::cli::commands()) {
    if (first != c.name) continue;
    taskanim::cli::Args args(argv + 2, argv + argc);
    if (!takePackagePath(args, c.name)) return 2;
    try {
      return c.run(args);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "taskanim %s: error: %s\n", c.name, e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "taskanim: unknown command '%s' (run 'taskanim --help' for the list)\n", first.c_str());
  return 2;
}
