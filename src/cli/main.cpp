// traction: the command-line front end. Thin: parses arguments, calls the library.
// Exit codes (docs/user-guide.md, "Exit codes"): 0 done, 1 failed, 2 usage
// error, 3 a sweep finished with failed trials, 130 interrupted.
#include "cli/app.hpp"

int main(int argc, char** argv) {
  return traction::cli::run_command_line(argc, argv,
                                         {"traction: multibody simulation of cervical traction therapy", {}});
}
