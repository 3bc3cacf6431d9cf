// gmsh MSH reader: format 4.1 (ASCII and binary) and 2.2 (ASCII).
//
// The file is read in one pass into plain lists (nodes, elements with their
// physical group); the mesh is built afterwards, once the highest element
// dimension is known, because the sections do not say which dimension the
// mesh has.
#include "transfer_lib/io/mesh_readers.hpp"
#include "transfer_lib/io/text_scanner.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <unordered_map>

namespace fsci::transfer::io
{
  namespace
  {
    struct ElementTypeInfo
    {
      int                     dim;
      int                     n_nodes;
      const char             *description;
      std::optional<CellType> cell_type; // empty: not supported
    };

    // gmsh's element types 1-31 (the fixed-order Lagrange elements). The
    // reader must know the node count of every type to parse an ASCII file,
    // so a type outside this table is an error of its own.
    const ElementTypeInfo *
    element_type_info(std::int64_t gmsh_type)
    {
      static const std::array<ElementTypeInfo, 31> table = {{
        {1, 2, "2-node line", {}},
        {2, 3, "3-node triangle", CellType::triangle},
        {2, 4, "4-node quadrangle", CellType::quadrilateral},
        {3, 4, "4-node tetrahedron", CellType::tetrahedron},
        {3, 8, "8-node hexahedron", CellType::hexahedron},
        {3, 6, "6-node prism", CellType::prism},
        {3, 5, "5-node pyramid", {}},
        {1, 3, "3-node second order line", {}},
        {2, 6, "6-node second order triangle", {}},
        {2, 9, "9-node second order quadrangle", {}},
        {3, 10, "10-node second order tetrahedron", {}},
        {3, 27, "27-node second order hexahedron", {}},
        {3, 18, "18-node second order prism", {}},
        {3, 14, "14-node second order pyramid", {}},
        {0, 1, "1-node point", {}},
        {2, 8, "8-node second order quadrangle", {}},
        {3, 20, "20-node second order hexahedron", {}},
        {3, 15, "15-node second order prism", {}},
        {3, 13, "13-node second order pyramid", {}},
        {2, 9, "9-node third order incomplete triangle", {}},
        {2, 10, "10-node third order triangle", {}},
        {2, 12, "12-node fourth order incomplete triangle", {}},
        {2, 15, "15-node fourth order triangle", {}},
        {2, 15, "15-node fifth order incomplete triangle", {}},
        {2, 21, "21-node fifth order triangle", {}},
        {1, 4, "4-node third order line", {}},
        {1, 5, "5-node fourth order line", {}},
        {1, 6, "6-node fifth order line", {}},
        {3, 20, "20-node third order tetrahedron", {}},
        {3, 35, "35-node fourth order tetrahedron", {}},
        {3, 56, "56-node fifth order tetrahedron", {}},
      }};
      if (gmsh_type < 1 || gmsh_type > static_cast<int>(table.size()))
        return nullptr;
      return &table[gmsh_type - 1];
    }

    struct PendingElement
    {
      std::int64_t tag;
      int          gmsh_type;
      int          physical_tag; // 0: in no physical group
      std::size_t  first_node;   // into GmshParser::element_nodes
      std::size_t  file_offset;  // for error messages
    };

    class GmshParser
    {
    public:
      GmshParser(const std::string &path, std::optional<int> physical_filter)
          : scanner(path, internal::read_file_content(path))
          , physical_filter(physical_filter)
      {
      }

      GmshMesh
      parse();

    private:
      internal::TextScanner scanner;
      std::optional<int>    physical_filter;

      bool binary    = false;
      bool version_2 = false; // 2.2 rather than 4.1

      std::vector<PhysicalGroup> physical_groups;
      // (entity dimension, entity tag) -> physical tags, from $Entities.
      std::map<std::pair<int, int>, std::vector<int>> entity_physical_tags;

      std::vector<std::int64_t>               node_file_tags;
      std::vector<double>                     node_coordinates; // 3 each
      std::unordered_map<std::int64_t, Index> node_index_of_tag;
      std::vector<PendingElement>             elements;
      std::vector<std::int64_t>               element_nodes;

      void
      read_mesh_format();
      void
      read_physical_names();
      void
      read_entities();
      void
      read_nodes_v41();
      void
      read_elements_v41();
      void
      read_nodes_v22();
      void
      read_elements_v22();
      void
      skip_section(std::string_view name);
      void
      begin_binary_block();
      void
      end_section(std::string_view name);

      void
      add_node(std::int64_t tag, double x, double y, double z);
      int
      choose_physical_tag(const std::vector<int> &tags) const;

      // Numbers in the encoding of the file: text in ASCII files; in binary
      // 4.1 files, `size_t` counts and tags, `int` small integers, `double`.
      std::int64_t
      read_count(const std::string &context);
      int
      read_int(const std::string &context);
      double
      read_real(const std::string &context);

      // Where the next entry starts, for messages about it (no blanks are
      // skipped in binary data: they are data).
      std::size_t
      entry_position()
      {
        return binary ? scanner.position() : scanner.start_of_next_word();
      }

      GmshMesh
      build_mesh() const;
    };

    std::int64_t
    GmshParser::read_count(const std::string &context)
    {
      if (binary)
        {
          const auto value = scanner.read_binary<std::uint64_t>(context);
          if (value > static_cast<std::uint64_t>(INT64_MAX))
            scanner.fail("invalid " + context);
          return static_cast<std::int64_t>(value);
        }
      return scanner.read_integer(context);
    }

    int
    GmshParser::read_int(const std::string &context)
    {
      if (binary)
        return scanner.read_binary<std::int32_t>(context);
      const std::size_t  begin = scanner.start_of_next_word();
      const std::int64_t value = scanner.read_integer(context);
      if (value < INT32_MIN || value > INT32_MAX)
        scanner.fail_at(begin, context + " out of range");
      return static_cast<int>(value);
    }

    double
    GmshParser::read_real(const std::string &context)
    {
      if (binary)
        return scanner.read_binary<double>(context);
      return scanner.read_double(context);
    }

    GmshMesh
    GmshParser::parse()
    {
      bool have_format = false, have_nodes = false, have_elements = false;
      while (true)
        {
          scanner.skip_whitespace();
          if (scanner.at_end())
            break;
          const std::size_t      begin   = scanner.position();
          const std::string_view section = scanner.next_word();
          if (!have_format && section != "$MeshFormat")
            scanner.fail_at(begin,
                            "not a gmsh file: it must start with $MeshFormat");
          if (section == "$MeshFormat")
            {
              read_mesh_format();
              have_format = true;
            }
          else if (section == "$PhysicalNames")
            read_physical_names();
          else if (section == "$Entities" && !version_2)
            read_entities();
          else if (section == "$Nodes")
            {
              version_2 ? read_nodes_v22() : read_nodes_v41();
              have_nodes = true;
            }
          else if (section == "$Elements")
            {
              version_2 ? read_elements_v22() : read_elements_v41();
              have_elements = true;
            }
          else if (section == "$PartitionedEntities")
            scanner.fail_at(begin,
                            "partitioned meshes are not supported: write the "
                            "mesh unpartitioned");
          else if (!section.empty() && section.front() == '$')
            skip_section(section.substr(1));
          else
            scanner.fail_at(begin,
                            "expected a section ($Name), found '" +
                              std::string(section) + "'");
        }
      if (!have_format)
        scanner.fail("the file is empty");
      if (!have_nodes)
        scanner.fail("the file has no $Nodes section");
      if (!have_elements)
        scanner.fail("the file has no $Elements section");
      return build_mesh();
    }

    void
    GmshParser::read_mesh_format()
    {
      const std::size_t      begin   = scanner.start_of_next_word();
      const std::string_view version = scanner.next_word();
      if (version == "2.2")
        version_2 = true;
      else if (version != "4.1")
        scanner.fail_at(begin,
                        "MSH version " + std::string(version) +
                          " is not supported (4.1 or 2.2 only; gmsh writes "
                          "4.1 with -format msh41)");
      const std::int64_t file_type = scanner.read_integer("file type");
      const std::int64_t data_size = scanner.read_integer("data size");
      if (file_type != 0 && file_type != 1)
        scanner.fail_at(begin, "file type must be 0 (ASCII) or 1 (binary)");
      binary = file_type == 1;
      if (binary && version_2)
        scanner.fail_at(begin,
                        "binary MSH 2.2 is not supported (use 4.1 binary or "
                        "2.2 ASCII)");
      if (binary)
        {
          if (data_size != static_cast<std::int64_t>(sizeof(std::uint64_t)))
            scanner.fail_at(begin,
                            "binary data size " + std::to_string(data_size) +
                              " is not supported (8 only)");
          begin_binary_block();
          const auto one = scanner.read_binary<std::int32_t>("byte order mark");
          if (one != 1)
            scanner.fail("the byte order of the binary file differs from "
                         "this machine's");
          scanner.binary_mode = false;
        }
      end_section("MeshFormat");
    }

    void
    GmshParser::begin_binary_block()
    {
      // Binary data starts right after the single line break that ends the
      // header line; anything more would be part of the data.
      if (scanner.peek() != '\n')
        scanner.fail("expected the end of the line before binary data");
      scanner.set_position(scanner.position() + 1);
      scanner.binary_mode = true;
    }

    void
    GmshParser::end_section(std::string_view name)
    {
      scanner.expect_word("$End" + std::string(name),
                          "to close $" + std::string(name) +
                            " (a count in the section does not match its "
                            "content?)");
      scanner.binary_mode = false;
    }

    void
    GmshParser::skip_section(std::string_view name)
    {
      const std::string end   = "\n$End" + std::string(name);
      const auto        found = scanner.text().find(end, scanner.position());
      if (found == std::string_view::npos)
        scanner.fail("section $" + std::string(name) +
                     " is not closed by $End" + std::string(name));
      scanner.set_position(found + end.size());
    }

    void
    GmshParser::read_physical_names()
    {
      // Text even in binary files.
      const std::int64_t n_names = scanner.read_integer("number of names");
      for (std::int64_t i = 0; i < n_names; ++i)
        {
          PhysicalGroup group;
          group.dim =
            static_cast<int>(scanner.read_integer("physical dimension"));
          group.tag = static_cast<int>(scanner.read_integer("physical tag"));
          scanner.skip_whitespace();
          if (scanner.peek() != '"')
            scanner.fail("expected a quoted physical name");
          const std::size_t open     = scanner.position();
          const std::size_t close    = scanner.text().find('"', open + 1);
          const std::size_t line_end = scanner.text().find('\n', open);
          if (close == std::string_view::npos || close > line_end)
            scanner.fail("the physical name is not closed by '\"' on its line");
          group.name =
            std::string(scanner.text().substr(open + 1, close - open - 1));
          scanner.set_position(close + 1);
          physical_groups.push_back(std::move(group));
        }
      end_section("PhysicalNames");
    }

    void
    GmshParser::read_entities()
    {
      if (binary)
        begin_binary_block();
      std::array<std::int64_t, 4> counts;
      for (auto &count : counts)
        count = read_count("number of entities");
      for (int dim = 0; dim < 4; ++dim)
        for (std::int64_t i = 0; i < counts[dim]; ++i)
          {
            const int tag = read_int("entity tag");
            // Points have a position, the other entities a bounding box.
            for (int k = 0; k < (dim == 0 ? 3 : 6); ++k)
              read_real("entity coordinate");
            const std::int64_t n_physical =
              read_count("number of physical tags");
            if (n_physical < 0 || n_physical > 1'000'000)
              scanner.fail("implausible number of physical tags " +
                           std::to_string(n_physical));
            std::vector<int> tags;
            for (std::int64_t k = 0; k < n_physical; ++k)
              tags.push_back(read_int("physical tag"));
            entity_physical_tags[{dim, tag}] = std::move(tags);
            if (dim > 0)
              {
                const std::int64_t n_bounding =
                  read_count("number of bounding entities");
                if (n_bounding < 0 || n_bounding > 100'000'000)
                  scanner.fail("implausible number of bounding entities " +
                               std::to_string(n_bounding));
                for (std::int64_t k = 0; k < n_bounding; ++k)
                  read_int("bounding entity tag");
              }
          }
      end_section("Entities");
    }

    void
    GmshParser::add_node(std::int64_t tag, double x, double y, double z)
    {
      const auto index = static_cast<Index>(node_file_tags.size());
      if (!node_index_of_tag.emplace(tag, index).second)
        scanner.fail("node tag " + std::to_string(tag) + " is defined twice");
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
        scanner.fail("node tag " + std::to_string(tag) +
                     " has a coordinate that is not a finite number");
      node_file_tags.push_back(tag);
      node_coordinates.insert(node_coordinates.end(), {x, y, z});
    }

    void
    GmshParser::read_nodes_v41()
    {
      if (binary)
        begin_binary_block();
      const std::int64_t n_blocks = read_count("number of node blocks");
      const std::int64_t n_nodes  = read_count("number of nodes");
      read_count("minimum node tag");
      read_count("maximum node tag");
      if (n_nodes < 0 || n_nodes > INT32_MAX)
        scanner.fail("unsupported number of nodes " + std::to_string(n_nodes));
      // Per node at least a tag and three coordinates.
      scanner.require_room_for(n_nodes, binary ? 32 : 8, "nodes");
      node_file_tags.reserve(n_nodes);
      node_coordinates.reserve(3 * n_nodes);
      std::vector<std::int64_t> block_tags;
      for (std::int64_t block = 0; block < n_blocks; ++block)
        {
          const int entity_dim = read_int("entity dimension");
          read_int("entity tag");
          const int          parametric = read_int("parametric flag");
          const std::int64_t n_in_block =
            read_count("number of nodes in block");
          if (n_in_block < 0 ||
              static_cast<std::int64_t>(node_file_tags.size()) + n_in_block >
                n_nodes)
            scanner.fail("node block " + std::to_string(block) +
                         " holds more nodes than the section declares (" +
                         std::to_string(n_nodes) + ")");
          block_tags.resize(n_in_block);
          for (auto &tag : block_tags)
            tag = read_count("node tag");
          for (const std::int64_t tag : block_tags)
            {
              const double x = read_real("node x");
              const double y = read_real("node y");
              const double z = read_real("node z");
              if (parametric != 0)
                for (int k = 0; k < entity_dim; ++k)
                  read_real("node parametric coordinate");
              add_node(tag, x, y, z);
            }
        }
      if (static_cast<std::int64_t>(node_file_tags.size()) != n_nodes)
        scanner.fail("$Nodes declares " + std::to_string(n_nodes) +
                     " nodes, its blocks hold " +
                     std::to_string(node_file_tags.size()));
      end_section("Nodes");
    }

    int
    GmshParser::choose_physical_tag(const std::vector<int> &tags) const
    {
      if (tags.empty())
        return 0;
      if (physical_filter &&
          std::find(tags.begin(), tags.end(), *physical_filter) != tags.end())
        return *physical_filter;
      return tags.front();
    }

    void
    GmshParser::read_elements_v41()
    {
      if (binary)
        begin_binary_block();
      const std::int64_t n_blocks   = read_count("number of element blocks");
      const std::int64_t n_elements = read_count("number of elements");
      read_count("minimum element tag");
      read_count("maximum element tag");
      if (n_elements < 0 || n_elements > INT32_MAX)
        scanner.fail("unsupported number of elements " +
                     std::to_string(n_elements));
      std::int64_t n_read = 0;
      for (std::int64_t block = 0; block < n_blocks; ++block)
        {
          const std::size_t  block_begin = entry_position();
          const int          entity_dim  = read_int("entity dimension");
          const int          entity_tag  = read_int("entity tag");
          const int          gmsh_type   = read_int("element type");
          const std::int64_t n_in_block =
            read_count("number of elements in block");
          const ElementTypeInfo *info = element_type_info(gmsh_type);
          if (info == nullptr)
            scanner.fail_at(block_begin,
                            "unknown gmsh element type " +
                              std::to_string(gmsh_type) +
                              " (supported: first-order triangles, "
                              "quadrangles, tetrahedra, hexahedra, prisms)");
          if (n_in_block < 0 || n_read + n_in_block > n_elements)
            scanner.fail_at(block_begin,
                            "element block " + std::to_string(block) +
                              " holds more elements than the section "
                              "declares (" +
                              std::to_string(n_elements) + ")");
          const auto physical =
            entity_physical_tags.find({entity_dim, entity_tag});
          const int physical_tag = physical == entity_physical_tags.end() ?
                                     0 :
                                     choose_physical_tag(physical->second);
          for (std::int64_t i = 0; i < n_in_block; ++i)
            {
              PendingElement element;
              element.file_offset  = entry_position();
              element.tag          = read_count("element tag");
              element.gmsh_type    = gmsh_type;
              element.physical_tag = physical_tag;
              element.first_node   = element_nodes.size();
              for (int k = 0; k < info->n_nodes; ++k)
                element_nodes.push_back(read_count("element node tag"));
              elements.push_back(element);
            }
          n_read += n_in_block;
        }
      if (n_read != n_elements)
        scanner.fail("$Elements declares " + std::to_string(n_elements) +
                     " elements, its blocks hold " + std::to_string(n_read));
      end_section("Elements");
    }

    void
    GmshParser::read_nodes_v22()
    {
      const std::int64_t n_nodes = scanner.read_integer("number of nodes");
      if (n_nodes < 0 || n_nodes > INT32_MAX)
        scanner.fail("unsupported number of nodes " + std::to_string(n_nodes));
      scanner.require_room_for(n_nodes, 8, "nodes"); // "1 0 0 0\n"
      node_file_tags.reserve(n_nodes);
      node_coordinates.reserve(3 * n_nodes);
      for (std::int64_t i = 0; i < n_nodes; ++i)
        {
          const std::int64_t tag = scanner.read_integer("node tag");
          const double       x   = scanner.read_double("node x");
          const double       y   = scanner.read_double("node y");
          const double       z   = scanner.read_double("node z");
          add_node(tag, x, y, z);
        }
      end_section("Nodes");
    }

    void
    GmshParser::read_elements_v22()
    {
      const std::int64_t n_elements =
        scanner.read_integer("number of elements");
      if (n_elements < 0 || n_elements > INT32_MAX)
        scanner.fail("unsupported number of elements " +
                     std::to_string(n_elements));
      for (std::int64_t i = 0; i < n_elements; ++i)
        {
          scanner.skip_whitespace();
          PendingElement element;
          element.file_offset          = scanner.position();
          element.tag                  = scanner.read_integer("element tag");
          const std::int64_t gmsh_type = scanner.read_integer("element type");
          const ElementTypeInfo *info  = element_type_info(gmsh_type);
          if (info == nullptr)
            scanner.fail_at(element.file_offset,
                            "element tag " + std::to_string(element.tag) +
                              " has the unknown gmsh element type " +
                              std::to_string(gmsh_type));
          element.gmsh_type         = static_cast<int>(gmsh_type);
          const std::int64_t n_tags = scanner.read_integer("number of tags");
          if (n_tags < 0 || n_tags > 1000)
            scanner.fail_at(element.file_offset,
                            "element tag " + std::to_string(element.tag) +
                              " has an implausible number of tags " +
                              std::to_string(n_tags));
          // The first tag is the physical group, the second the elementary
          // entity; the rest (partitions) do not matter here.
          std::vector<int> physical;
          for (std::int64_t k = 0; k < n_tags; ++k)
            {
              const std::int64_t value =
                scanner.read_integer("element tag list");
              if (k == 0 && value != 0)
                physical.push_back(static_cast<int>(value));
            }
          element.physical_tag = choose_physical_tag(physical);
          element.first_node   = element_nodes.size();
          for (int k = 0; k < info->n_nodes; ++k)
            element_nodes.push_back(scanner.read_integer("element node tag"));
          elements.push_back(element);
        }
      end_section("Elements");
    }

    GmshMesh
    GmshParser::build_mesh() const
    {
      // Errors found here point back into the element sections.
      internal::TextScanner locator = scanner;
      locator.binary_mode           = binary;

      int top_dim = 0;
      for (const auto &element : elements)
        top_dim = std::max(top_dim, element_type_info(element.gmsh_type)->dim);
      if (top_dim < 2)
        locator.fail_in_file(
          "the mesh has no surface or volume elements (highest "
          "element dimension " +
          std::to_string(top_dim) + ")");

      GmshMesh result;
      result.physical_groups  = physical_groups;
      FiniteElementMesh &mesh = result.mesh;
      mesh.dim                = top_dim;
      mesh.name               = scanner.path();
      mesh.cell_offsets       = {0};

      std::vector<bool> node_used(node_file_tags.size(), false);
      // First pass: the kept cells and the nodes they use, with the original
      // (file) node indices; renumbered in the second pass.
      std::vector<Index> cell_file_nodes;
      for (const auto &element : elements)
        {
          const ElementTypeInfo &info = *element_type_info(element.gmsh_type);
          if (info.dim != top_dim)
            continue;
          if (physical_filter && element.physical_tag != *physical_filter)
            continue;
          if (!info.cell_type)
            locator.fail_at(element.file_offset,
                            "element tag " + std::to_string(element.tag) +
                              " is a " + info.description + " (gmsh type " +
                              std::to_string(element.gmsh_type) +
                              "): only first-order triangles, quadrangles, "
                              "tetrahedra, hexahedra and prisms are supported");
          for (int k = 0; k < info.n_nodes; ++k)
            {
              const std::int64_t tag   = element_nodes[element.first_node + k];
              const auto         found = node_index_of_tag.find(tag);
              if (found == node_index_of_tag.end())
                locator.fail_at(element.file_offset,
                                "element tag " + std::to_string(element.tag) +
                                  " refers to node tag " + std::to_string(tag) +
                                  ", which $Nodes does not define");
              cell_file_nodes.push_back(found->second);
              node_used[found->second] = true;
            }
          mesh.cell_types.push_back(*info.cell_type);
          mesh.cell_offsets.push_back(
            static_cast<Index>(cell_file_nodes.size()));
          result.cell_physical_tags.push_back(element.physical_tag);
        }
      if (mesh.cell_types.empty())
        {
          std::string reason = "no " + std::to_string(top_dim) + "D cells";
          if (physical_filter)
            reason += " in physical group " + std::to_string(*physical_filter);
          locator.fail_in_file(reason);
        }

      std::vector<Index> new_index(node_file_tags.size(), -1);
      Index              n_used = 0;
      for (std::size_t i = 0; i < new_index.size(); ++i)
        if (node_used[i])
          new_index[i] = n_used++;

      mesh.cell_nodes.reserve(cell_file_nodes.size());
      for (const Index file_node : cell_file_nodes)
        mesh.cell_nodes.push_back(new_index[file_node]);

      mesh.points.resize(static_cast<std::size_t>(top_dim) * n_used);
      result.node_tags.resize(n_used);
      double extent = 0.0;
      for (std::size_t i = 0; i < new_index.size(); ++i)
        if (new_index[i] >= 0)
          for (int d = 0; d < 3; ++d)
            extent = std::max(extent, std::abs(node_coordinates[3 * i + d]));
      for (std::size_t i = 0; i < new_index.size(); ++i)
        {
          const Index node = new_index[i];
          if (node < 0)
            continue;
          result.node_tags[node] = node_file_tags[i];
          for (int d = 0; d < top_dim; ++d)
            mesh.points[top_dim * node + d] = node_coordinates[3 * i + d];
          const double z = node_coordinates[3 * i + 2];
          if (top_dim == 2 && std::abs(z) > 1e-12 * std::max(extent, 1e-300))
            locator.fail_in_file("node tag " +
                                 std::to_string(node_file_tags[i]) +
                                 " has z = " + std::to_string(z) +
                                 ": a 2D mesh must lie in the plane z = 0");
        }
      return result;
    }
  } // namespace

  std::string
  GmshMesh::physical_name(int dim, int tag) const
  {
    for (const auto &group : physical_groups)
      if (group.dim == dim && group.tag == tag)
        return group.name;
    return {};
  }

  GmshMesh
  read_gmsh(const std::string &path, std::optional<int> physical_tag)
  {
    GmshParser parser(path, physical_tag);
    return parser.parse();
  }
} // namespace fsci::transfer::io
