// fsci-transfer: see transfer_command.hpp for the options and the output.
#include "transfer_lib/cli/transfer_command.hpp"

#include <iostream>

int
main(int argc, char **argv)
{
  const std::vector<std::string> arguments(argv + 1, argv + argc);
  return fsci::transfer::cli::run_transfer_command(arguments,
                                                   std::cout,
                                                   std::cerr);
}
