#ifndef FSCI_SOLID_GMSH_PHYSICAL_NAMES_H
#define FSCI_SOLID_GMSH_PHYSICAL_NAMES_H

#include <string>
#include <vector>

namespace fsci::solid
{
  /**
   * One entry of the `$PhysicalNames` section of a gmsh mesh file: the
   * dimension of the physical group, its numeric tag (which deal.II's
   * GridIn::read_msh turns into a material or boundary id) and its name.
   */
  struct PhysicalGroup
  {
    int         dimension;
    int         tag;
    std::string name;
  };

  /**
   * Read the `$PhysicalNames` section of a gmsh `.msh` file (formats 2.2 and
   * 4.x, ASCII or binary: the section is text in all of them). deal.II 9.4's
   * reader keeps the numeric tags but drops the names, and the parameter
   * files refer to bodies and boundaries by name. A file without the section
   * gives an empty list; a malformed section throws InputError naming the file
   * and line.
   */
  std::vector<PhysicalGroup>
  read_gmsh_physical_names(const std::string &file_name);
} // namespace fsci::solid

#endif
