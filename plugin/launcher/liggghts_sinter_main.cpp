// liggghts-sinter: the stock LIGGGHTS main() plus plugin loading.
//
// Plugins (shared libraries whose static initialisers register contact
// models with LIGGGHTS' factories) are loaded before the LAMMPS instance is
// made, from, in this order:
//   -plugin FILE (or --plugin FILE), repeatable; removed from the arguments
//   the environment variable LIGGGHTS_PLUGINS, a colon-separated list
// If neither names a plugin, the sintering plugin installed beside the
// launcher (../lib/libliggghts_sinter.so) is loaded. Everything else,
// arguments, signals and exit codes, is exactly as with `liggghts`.
#include <dlfcn.h>
#include <mpi.h>
#include <signal.h>
#include <string.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "input.h"
#include "lammps.h"
#include "signal_handling.h"

namespace {

std::vector<std::string> splitColons(const char* list) {
  std::vector<std::string> out;
  std::string item;
  for (const char* p = list; ; ++p) {
    if (*p == ':' || *p == '\0') {
      if (!item.empty()) out.push_back(item);
      item.clear();
      if (*p == '\0') break;
    } else {
      item += *p;
    }
  }
  return out;
}

// Strips -plugin/--plugin FILE from argv and returns the files.
std::vector<std::string> takePluginOptions(int& argc, char** argv) {
  std::vector<std::string> plugins;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const bool isOption = strcmp(argv[i], "-plugin") == 0 || strcmp(argv[i], "--plugin") == 0;
    if (isOption && i + 1 < argc) {
      plugins.push_back(argv[++i]);
    } else if (isOption) {
      fprintf(stderr, "liggghts-sinter: %s needs a file name\n", argv[i]);
      exit(1);
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  argv[argc] = nullptr;
  return plugins;
}

std::string bundledPlugin() {
  char exe[4096];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n <= 0) return std::string();
  exe[n] = '\0';
  std::string dir(exe);
  dir.erase(dir.find_last_of('/'));
  return dir + "/../lib/libliggghts_sinter.so";
}

void loadPlugins(const std::vector<std::string>& plugins) {
  for (std::string file : plugins) {
    // dlopen() looks a name without '/' up in the library path, not in the
    // working directory: "-plugin libX.so" means the file ./libX.so
    if (file.find('/') == std::string::npos && access(file.c_str(), F_OK) == 0) file = "./" + file;
    if (!dlopen(file.c_str(), RTLD_NOW | RTLD_GLOBAL)) {
      fprintf(stderr, "liggghts-sinter: cannot load plugin %s: %s\n", file.c_str(), dlerror());
      exit(1);
    }
  }
}

void installSignalHandlers() {
  struct sigaction int_action, usr1_action;
  memset(&int_action, 0, sizeof int_action);
  memset(&usr1_action, 0, sizeof usr1_action);
  int_action.sa_handler = LAMMPS_NS::SignalHandler::int_handler;
  sigaction(SIGINT, &int_action, nullptr);
  sigaction(SIGTERM, &int_action, nullptr);  // Open MPI turns SIGINT into SIGTERM
  usr1_action.sa_handler = LAMMPS_NS::SignalHandler::usr1_handler;
  sigaction(SIGUSR1, &usr1_action, nullptr);
}

}  // namespace

int main(int argc, char** argv) {
  // LIGGGHTS' Error::one prints to the screen and calls MPI_Abort without a
  // flush: with a block-buffered (piped) stdout the message would be lost.
  setvbuf(stdout, nullptr, _IOLBF, 0);
  std::vector<std::string> plugins = takePluginOptions(argc, argv);
  if (const char* env = getenv("LIGGGHTS_PLUGINS")) {
    for (const std::string& p : splitColons(env)) plugins.push_back(p);
  }
  if (plugins.empty()) plugins.push_back(bundledPlugin());

  installSignalHandlers();
  MPI_Init(&argc, &argv);
  loadPlugins(plugins);

  LAMMPS_NS::LAMMPS* lammps = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
  lammps->input->file();
  delete lammps;

  MPI_Finalize();
  return 0;
}
