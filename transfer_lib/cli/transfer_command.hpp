// The fsci-transfer command: builds the L2 projection between two mesh files
// for an analytic field, measures its error, conservation and cost, and
// writes metrics.json (and optionally the fields). The Snakemake pipeline
// calls it; its options and output keys are a contract with the pipeline.
//
//   fsci-transfer --source MESH --target MESH
//                 --direction
//                 nodal_to_cellwise|cellwise_to_nodal|nodal_to_nodal
//                 --field smooth|linear|constant
//                 [--threads N] [--repeat K] [--output metrics.json]
//                 [--fields out.h5]
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace fsci::transfer::cli
{
  // Exit codes: 0 success; 2 bad input (option, mesh file, output path), with
  // a message on `errors` naming the option or file; 1 an unexpected failure.
  int
  run_transfer_command(const std::vector<std::string> &arguments,
                       std::ostream                   &output,
                       std::ostream                   &errors);

  // The --help text.
  std::string
  usage();
} // namespace fsci::transfer::cli
