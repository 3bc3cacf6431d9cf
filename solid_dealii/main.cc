// fsci-solid: the deal.II solid of fsci.
//   fsci-solid <parameters.prm>   run (exit 0; 1 bad input; 2 the run stopped
//                                 early, reason in <base>_summary.json)
//   fsci-solid                    write the documented defaults and stop
#include "solid_dealii/input_error.h"
#include "solid_dealii/parameters.h"
#include "solid_dealii/thermo_elastic_problem.h"

#include <deal.II/base/mpi.h>
#include <iostream>

int
main(int argc, char *argv[])
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool                               is_root =
    dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  const std::string default_file = "fsci-solid-default.prm";

  if (argc < 2)
    {
      try
        {
          if (is_root)
            fsci::solid::write_default_parameters(default_file);
        }
      catch (const std::exception &error)
        {
          std::cerr << "fsci-solid: error: " << error.what() << std::endl;
          return 1;
        }
      if (is_root)
        std::cout << "fsci-solid: no parameter file given; wrote the "
                     "documented defaults to '"
                  << default_file << "'.\nUsage: fsci-solid <parameters.prm>"
                  << std::endl;
      return 0;
    }

  try
    {
      const auto parameters = fsci::solid::read_parameters(argv[1]);
      // Exit code 2 for a run that stopped early (unstable, see the
      // summary), 1 for bad input.
      const auto run = [&](auto &&problem) {
        problem.run();
        return problem.run_summary().stable() ? 0 : 2;
      };
      if (parameters->mesh.dimension == 2)
        return run(
          fsci::solid::ThermoElasticProblem<2>(*parameters, MPI_COMM_WORLD));
      else
        return run(
          fsci::solid::ThermoElasticProblem<3>(*parameters, MPI_COMM_WORLD));
    }
  catch (const fsci::solid::InputError &error)
    {
      std::cerr << "fsci-solid: input error: " << error.what() << std::endl;
      return 1;
    }
  catch (const std::exception &error)
    {
      std::cerr << "fsci-solid: error: " << error.what() << std::endl;
      return 2;
    }
  return 0;
}
