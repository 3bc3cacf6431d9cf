#include "transfer_lib/cli/transfer_command.hpp"

#include "transfer_lib/cli/discrete_fields.hpp"
#include "transfer_lib/cli/field_output.hpp"
#include "transfer_lib/cli/json_object.hpp"
#include "transfer_lib/io/mesh_readers.hpp"
#include "transfer_lib/projection/l2_projection.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <omp.h>
#include <optional>
#include <ostream>

namespace fsci::transfer::cli
{
  namespace
  {
    enum class Direction
    {
      nodal_to_cellwise,
      cellwise_to_nodal,
      nodal_to_nodal
    };

    struct CommandOptions
    {
      std::string   source_path;
      std::string   target_path;
      Direction     direction = Direction::nodal_to_cellwise;
      std::string   direction_name;
      AnalyticField field   = AnalyticField::smooth;
      int           threads = 1;
      int           repeat  = 1;
      std::string   metrics_path; // empty: standard output
      std::string   fields_path;  // empty: no fields
    };

    // Thrown for --help: not an error.
    struct HelpRequested
    {
    };

    int
    parse_positive_integer(const std::string &option, const std::string &text)
    {
      int value = 0;
      const auto [end, error] =
        std::from_chars(text.data(), text.data() + text.size(), value);
      if (error != std::errc() || end != text.data() + text.size() || value < 1)
        throw InputError(option + ": expected a positive integer, got '" +
                         text + "'");
      return value;
    }

    Direction
    parse_direction(const std::string &name)
    {
      if (name == "nodal_to_cellwise")
        return Direction::nodal_to_cellwise;
      if (name == "cellwise_to_nodal")
        return Direction::cellwise_to_nodal;
      if (name == "nodal_to_nodal")
        return Direction::nodal_to_nodal;
      throw InputError("--direction: unknown direction '" + name +
                       "' (nodal_to_cellwise, cellwise_to_nodal or "
                       "nodal_to_nodal)");
    }

    CommandOptions
    parse_options(const std::vector<std::string> &arguments)
    {
      const std::vector<std::string>     known = {"--source",
                                                  "--target",
                                                  "--direction",
                                                  "--field",
                                                  "--threads",
                                                  "--repeat",
                                                  "--output",
                                                  "--fields"};
      std::map<std::string, std::string> values;
      for (std::size_t i = 0; i < arguments.size(); ++i)
        {
          const std::string &argument = arguments[i];
          if (argument == "--help" || argument == "-h")
            throw HelpRequested{};
          if (argument.rfind("--", 0) != 0)
            throw InputError("unexpected argument '" + argument +
                             "' (options are --name value)");
          // --name value or --name=value.
          const std::size_t equals = argument.find('=');
          const std::string name   = argument.substr(0, equals);
          if (std::find(known.begin(), known.end(), name) == known.end())
            throw InputError("unknown option " + name);
          std::string value;
          if (equals != std::string::npos)
            value = argument.substr(equals + 1);
          else if (i + 1 < arguments.size())
            value = arguments[++i];
          else
            throw InputError(name + ": missing value");
          if (value.empty())
            throw InputError(name + ": empty value");
          if (!values.emplace(name, value).second)
            throw InputError(name + ": given twice");
        }
      for (const std::string required :
           {"--source", "--target", "--direction", "--field"})
        if (values.count(required) == 0)
          throw InputError(required + ": missing (required)");

      CommandOptions options;
      options.source_path    = values["--source"];
      options.target_path    = values["--target"];
      options.direction_name = values["--direction"];
      options.direction      = parse_direction(options.direction_name);
      options.field          = parse_analytic_field(values["--field"]);
      if (values.count("--threads"))
        options.threads =
          parse_positive_integer("--threads", values["--threads"]);
      if (values.count("--repeat"))
        options.repeat = parse_positive_integer("--repeat", values["--repeat"]);
      options.metrics_path = values["--output"];
      options.fields_path  = values["--fields"];
      return options;
    }

    // One side of the transfer: its mesh in the form its space needs.
    struct SideMesh
    {
      std::string                      path;
      Space                            space = Space::nodal;
      std::optional<FiniteElementMesh> finite_element; // nodal space
      std::optional<PolyhedralMesh>    polyhedral;     // cell-wise space

      int
      dim() const
      {
        return space == Space::nodal ? finite_element->dim : polyhedral->dim;
      }
      Index
      n_dofs() const
      {
        return space == Space::nodal ? finite_element->n_nodes() :
                                       polyhedral->n_cells();
      }
      Index
      n_cells() const
      {
        return space == Space::nodal ? finite_element->n_cells() :
                                       polyhedral->n_cells();
      }
      double
      measure() const
      {
        const std::vector<double> measures = space == Space::nodal ?
                                               cell_measures(*finite_element) :
                                               cell_measures(*polyhedral);
        return std::accumulate(measures.begin(), measures.end(), 0.0);
      }
    };

    SideMesh
    load_side(const std::string &option, const std::string &path, Space space)
    {
      SideMesh side;
      side.path  = path;
      side.space = space;
      try
        {
          const io::MeshFormat format = io::detect_mesh_format(path);
          if (space == Space::nodal)
            {
              if (format != io::MeshFormat::gmsh)
                throw InputError(path +
                                 ": an OpenFOAM mesh carries cell-wise values "
                                 "only; this direction needs a finite element "
                                 "mesh (.msh) here");
              side.finite_element = io::read_gmsh(path).mesh;
              validate(*side.finite_element);
            }
          else
            {
              side.polyhedral = format == io::MeshFormat::gmsh ?
                                  to_polyhedral(io::read_gmsh(path).mesh) :
                                  io::read_openfoam(path);
              validate(*side.polyhedral);
            }
        }
      catch (const InputError &error)
        {
          throw InputError(option + ": " + error.what());
        }
      return side;
    }

    L2Projection
    make_projection(const SideMesh          &from,
                    const SideMesh          &to,
                    const ProjectionOptions &options)
    {
      if (from.space == Space::nodal && to.space == Space::cellwise)
        return L2Projection::nodal_to_cellwise(*from.finite_element,
                                               *to.polyhedral,
                                               options);
      if (from.space == Space::cellwise && to.space == Space::nodal)
        return L2Projection::cellwise_to_nodal(*from.polyhedral,
                                               *to.finite_element,
                                               options);
      return L2Projection::nodal_to_nodal(*from.finite_element,
                                          *to.finite_element,
                                          options);
    }

    std::vector<double>
    exact_dofs(const SideMesh &side, AnalyticField field)
    {
      return side.space == Space::nodal ?
               nodal_values(*side.finite_element, field) :
               cell_means(*side.polyhedral, field);
    }

    std::vector<bool>
    covered_rows(const L2Projection &projection)
    {
      const SparseMatrix &matrix = projection.transfer_matrix();
      std::vector<bool>   covered(matrix.n_rows);
      for (Index row = 0; row < matrix.n_rows; ++row)
        covered[row] = matrix.row_offsets[row + 1] > matrix.row_offsets[row];
      return covered;
    }

    // L2 norms of the error of `values` (the image of `projection`, on the
    // side `side`) over the part of that side the projection covers.
    SquaredNorms
    covered_norms(const SideMesh            &side,
                  const std::vector<double> &values,
                  const L2Projection        &projection,
                  AnalyticField              field)
    {
      const std::vector<bool> covered = covered_rows(projection);
      if (side.space == Space::nodal)
        return nodal_squared_norms(*side.finite_element,
                                   values,
                                   covered,
                                   field);
      std::vector<double> weights = projection.covered_fraction();
      for (std::size_t c = 0; c < weights.size(); ++c)
        if (!covered[c])
          weights[c] = 0.0;
      return cellwise_squared_norms(*side.polyhedral, values, weights, field);
    }

    double
    seconds_since(std::chrono::steady_clock::time_point start)
    {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                           start)
        .count();
    }

    // Conservation of the transpose for target-side extensive values
    // g_k = (T f)_k D_k over the covered target dofs: |sum T^T g - sum g|,
    // relative to sum |g| because sum g itself vanishes for the smooth field
    // on symmetric domains. NaN when g is zero.
    double
    conservation_defect(const L2Projection        &projection,
                        const std::vector<double> &target_values,
                        const std::vector<bool>   &target_covered)
    {
      const std::vector<double> &diagonal = projection.diagonal();
      std::vector<double>        extensive(target_values.size(), 0.0);
      double                     total = 0.0, magnitude = 0.0;
      for (std::size_t k = 0; k < target_values.size(); ++k)
        if (target_covered[k])
          {
            extensive[k] = target_values[k] * diagonal[k];
            total += extensive[k];
            magnitude += std::abs(extensive[k]);
          }
      const std::vector<double> moved = projection.apply_transpose(extensive);
      const double              moved_total =
        std::accumulate(moved.begin(), moved.end(), 0.0);
      return magnitude > 0 ? std::abs(moved_total - total) / magnitude : NAN;
    }

    // max over covered target dofs of |(T 1)_k - 1|.
    double
    partition_of_unity_defect(const L2Projection      &projection,
                              const std::vector<bool> &target_covered)
    {
      const std::vector<double> image = projection.apply(
        std::vector<double>(projection.transfer_matrix().n_cols, 1.0));
      double defect = 0.0;
      for (std::size_t k = 0; k < image.size(); ++k)
        if (target_covered[k])
          defect = std::max(defect, std::abs(image[k] - 1));
      return defect;
    }

    std::string
    describe_side(const SideMesh &side)
    {
      const double cell_size =
        std::pow(side.measure() / side.n_cells(), 1.0 / side.dim());
      return JsonObject()
        .add("path", json_string(side.path))
        .add("cells", json_integer(side.n_cells()))
        .add("dofs", json_integer(side.n_dofs()))
        .add("h", json_number(cell_size))
        .str(2);
    }

    MeshFields
    describe_side_mesh(const std::string &group, const SideMesh &side)
    {
      return side.space == Space::nodal ?
               describe_mesh(group, *side.finite_element) :
               describe_mesh(group, *side.polyhedral);
    }

    void
    run(const CommandOptions &options, std::ostream &output)
    {
      const bool nodal_source =
        options.direction != Direction::cellwise_to_nodal;
      const bool nodal_target =
        options.direction != Direction::nodal_to_cellwise;
      const SideMesh source =
        load_side("--source",
                  options.source_path,
                  nodal_source ? Space::nodal : Space::cellwise);
      const SideMesh target =
        load_side("--target",
                  options.target_path,
                  nodal_target ? Space::nodal : Space::cellwise);
      if (source.dim() != target.dim())
        throw InputError("--source " + source.path + " is " +
                         std::to_string(source.dim()) + "D but --target " +
                         target.path + " is " + std::to_string(target.dim()) +
                         "D");

      omp_set_num_threads(options.threads);
      ProjectionOptions projection_options;
      projection_options.threads = options.threads;

      const std::vector<double> source_values =
        exact_dofs(source, options.field);

      // The assembly is timed as the best of `repeat` runs, like the apply:
      // a single run on a loaded machine says more about the load than
      // about the assembly.
      auto         assembly_start = std::chrono::steady_clock::now();
      L2Projection forward =
        make_projection(source, target, projection_options);
      double assembly_seconds = seconds_since(assembly_start);
      for (int r = 1; r < options.repeat; ++r)
        {
          assembly_start = std::chrono::steady_clock::now();
          forward        = make_projection(source, target, projection_options);
          assembly_seconds =
            std::min(assembly_seconds, seconds_since(assembly_start));
        }

      std::vector<double> target_values(target.n_dofs());
      const auto          apply_start = std::chrono::steady_clock::now();
      for (int r = 0; r < options.repeat; ++r)
        forward.apply(source_values.data(), target_values.data());
      const double apply_seconds = seconds_since(apply_start) / options.repeat;

      const SquaredNorms target_norms =
        covered_norms(target, target_values, forward, options.field);

      const L2Projection reverse =
        make_projection(target, source, projection_options);
      const std::vector<double> round_trip = reverse.apply(target_values);
      const SquaredNorms        source_norms =
        covered_norms(source, round_trip, reverse, options.field);

      const std::vector<bool> target_covered = covered_rows(forward);
      const bool              any_covered =
        std::find(target_covered.begin(), target_covered.end(), true) !=
        target_covered.end();
      const double conservation =
        conservation_defect(forward, target_values, target_covered);
      const double partition_of_unity =
        any_covered ? partition_of_unity_defect(forward, target_covered) : NAN;

      std::vector<std::string> warnings;
      for (const std::string &warning : forward.warnings())
        warnings.push_back(json_string(warning));
      for (const std::string &warning : reverse.warnings())
        warnings.push_back(json_string("reverse operator: " + warning));
      if (!any_covered)
        warnings.push_back(json_string(
          "no target degree of freedom is covered by the source mesh"));
      // An error norm over an empty covered region is not zero but
      // undefined: reported as null, with the reason.
      const bool target_region = target_norms.measure > 0;
      const bool source_region = source_norms.measure > 0;
      if (any_covered && !target_region)
        warnings.push_back(json_string(
          "no target cell has all its degrees of freedom covered: l2_error "
          "is undefined"));
      if (!source_region)
        warnings.push_back(json_string(
          "no source cell has all its degrees of freedom covered by the "
          "reverse operator: round_trip_l2_error is undefined"));

      const double l2_error =
        target_region ? std::sqrt(target_norms.error) : NAN;
      const double l2_norm_exact =
        target_region ? std::sqrt(target_norms.exact) : NAN;
      const double round_trip_l2_error =
        source_region ? std::sqrt(source_norms.error) : NAN;
      const AssemblyStatistics &statistics = forward.statistics();
      const std::string         metrics =
        JsonObject()
          .add("direction", json_string(options.direction_name))
          .add("dim", json_integer(source.dim()))
          .add("field", json_string(name_of(options.field)))
          .add("threads", json_integer(options.threads))
          .add("repeat", json_integer(options.repeat))
          .add("source", describe_side(source))
          .add("target", describe_side(target))
          .add("candidates", json_integer(statistics.candidates))
          .add("pairs", json_integer(statistics.pairs))
          .add("nnz", json_integer(forward.transfer_matrix().nnz()))
          .add("assembly_seconds", json_number(assembly_seconds))
          .add("broad_phase_seconds",
               json_number(statistics.broad_phase_seconds))
          .add("apply_seconds", json_number(apply_seconds))
          .add("l2_error", json_number(l2_error))
          .add("l2_norm_exact", json_number(l2_norm_exact))
          .add("relative_l2_error",
               json_number(l2_norm_exact > 0 ? l2_error / l2_norm_exact : NAN))
          .add("round_trip_l2_error", json_number(round_trip_l2_error))
          .add("conservation_defect", json_number(conservation))
          .add("partition_of_unity_defect", json_number(partition_of_unity))
          .add("overlap_measure", json_number(forward.overlap_measure()))
          .add("uncovered_source_measure",
               json_number(forward.uncovered_source_measure()))
          .add("uncovered_target_dofs",
               json_integer(forward.uncovered_target_dofs()))
          .add("warnings", json_array(warnings))
          .str() +
        "\n";

      if (!options.fields_path.empty())
        {
          const std::string field  = name_of(options.field);
          MeshFields source_fields = describe_side_mesh("source", source);
          source_fields.fields     = {{field, nodal_source, source_values},
                                      {field + "_round_trip",
                                       nodal_source,
                                       round_trip}};
          MeshFields target_fields = describe_side_mesh("target", target);
          target_fields.fields     = {{field, nodal_target, target_values},
                                      {field + "_exact",
                                       nodal_target,
                                       exact_dofs(target, options.field)}};
          try
            {
              write_fields(options.fields_path, {source_fields, target_fields});
            }
          catch (const InputError &error)
            {
              throw InputError(std::string("--fields: ") + error.what());
            }
        }

      if (options.metrics_path.empty())
        output << metrics;
      else
        {
          std::ofstream file(options.metrics_path);
          file << metrics;
          if (!file)
            throw InputError("--output: cannot write " + options.metrics_path);
        }
    }
  } // namespace

  std::string
  usage()
  {
    return "usage: fsci-transfer --source MESH --target MESH\n"
           "         --direction nodal_to_cellwise|cellwise_to_nodal|"
           "nodal_to_nodal\n"
           "         --field smooth|linear|constant\n"
           "         [--threads N] [--repeat K] [--output metrics.json] "
           "[--fields out.h5]\n"
           "MESH: a gmsh .msh file, or an OpenFOAM case or polyMesh directory\n"
           "(cell-wise sides only). Metrics go to --output, else to standard\n"
           "output; --fields writes out.h5 and out.xdmf. --threads defaults to "
           "1,\n--repeat (assemblies and applications of T, timed) to 1.\n";
  }

  int
  run_transfer_command(const std::vector<std::string> &arguments,
                       std::ostream                   &output,
                       std::ostream                   &errors)
  {
    try
      {
        run(parse_options(arguments), output);
        return 0;
      }
    catch (const HelpRequested &)
      {
        output << usage();
        return 0;
      }
    catch (const InputError &error)
      {
        errors << "fsci-transfer: " << error.what() << "\n";
        return 2;
      }
    catch (const std::exception &error)
      {
        errors << "fsci-transfer: internal error: " << error.what() << "\n";
        return 1;
      }
  }
} // namespace fsci::transfer::cli
