// taskanim: the command-line front end of TaskAnim.

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "anim/cli/commands.hpp"

namespace {

void printUsage(std::FILE* out) {
  std::fprintf(out,
               "TaskAnim %s: task-level animation and ergonomics of people and robots\n\n"
               "usage: taskanim <command> [arguments]    taskanim <command> --help\n\ncommands:\n",
               TASKANIM_VERSION);
  for (const auto& c : taskanim::cli::commands()) std::fprintf(out, "  %-10s %s\n", c.name, c.summary);
  std::fprintf(out, "\noptions:\n  --help     this text\n  --version  print the version\n");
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
    try {
      return c.run(taskanim::cli::Args(argv + 2, argv + argc));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "taskanim %s: error: %s\n", c.name, e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "taskanim: unknown command '%s' (run 'taskanim --help' for the list)\n", first.c_str());
  return 2;
}
