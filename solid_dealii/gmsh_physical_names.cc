#include "solid_dealii/gmsh_physical_names.h"

#include "solid_dealii/input_error.h"

#include <fstream>
#include <sstream>

namespace fsci::solid
{
  std::vector<PhysicalGroup>
  read_gmsh_physical_names(const std::string &file_name)
  {
    std::ifstream file(file_name, std::ios::binary);
    if (!file)
      throw InputError("cannot open the gmsh mesh file '" + file_name + "'");

    std::vector<PhysicalGroup> groups;
    std::string                line;
    unsigned int               line_number = 0;
    const auto                 fail        = [&](const std::string &what) {
      throw InputError("gmsh mesh file '" + file_name + "', line " +
                       std::to_string(line_number) + ": " + what);
    };

    while (std::getline(file, line))
      {
        ++line_number;
        if (!line.empty() && line.back() == '\r')
          line.pop_back();
        // The section precedes the entities and nodes in every format
        // version; stopping there avoids scanning binary node data.
        if (line == "$Nodes" || line == "$Entities")
          break;
        if (line != "$PhysicalNames")
          continue;

        if (!std::getline(file, line))
          fail("the $PhysicalNames section ends before its count");
        ++line_number;
        std::istringstream count_stream(line);
        int                count = -1;
        if (!(count_stream >> count) || count < 0)
          fail("expected the number of physical names, found '" + line + "'");

        for (int i = 0; i < count; ++i)
          {
            if (!std::getline(file, line))
              fail("the $PhysicalNames section ends after " +
                   std::to_string(i) + " of " + std::to_string(count) +
                   " names");
            ++line_number;
            std::istringstream entry(line);
            PhysicalGroup      group;
            if (!(entry >> group.dimension >> group.tag))
              fail("expected 'dimension tag \"name\"', found '" + line + "'");
            const auto first_quote = line.find('"');
            const auto last_quote  = line.rfind('"');
            if (first_quote == std::string::npos || last_quote == first_quote)
              fail("the physical name is not quoted in '" + line + "'");
            group.name =
              line.substr(first_quote + 1, last_quote - first_quote - 1);
            groups.push_back(group);
          }

        if (!std::getline(file, line))
          line.clear();
        ++line_number;
        if (!line.empty() && line.back() == '\r')
          line.pop_back();
        if (line != "$EndPhysicalNames")
          fail("expected $EndPhysicalNames after " + std::to_string(count) +
               " names, found '" + line + "'");
        break;
      }
    return groups;
  }
} // namespace fsci::solid
