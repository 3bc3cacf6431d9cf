// fsci-solid: the deal.II solid of fsci.
//   fsci-solid <parameters.prm>   run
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
      if (parameters->mesh.dimension == 2)
        fsci::solid::ThermoElasticProblem<2>(*parameters, MPI_COMM_WORLD).run();
      else
        fsci::solid::ThermoElasticProblem<3>(*parameters, MPI_COMM_WORLD).run();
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
