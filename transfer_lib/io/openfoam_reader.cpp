// OpenFOAM polyMesh reader (points, faces, owner, neighbour, boundary), ASCII
// or binary, plain or gzipped, and the reduction of a one-cell-thick mesh to
// its 2D polygons.
#include "transfer_lib/io/mesh_readers.hpp"
#include "transfer_lib/io/text_scanner.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>

namespace fsci::transfer::io
{
  namespace
  {
    namespace filesystem = std::filesystem;

    bool
    is_punctuation(char c)
    {
      return c == '(' || c == ')' || c == '{' || c == '}' || c == ';';
    }

    bool
    is_blank(char c)
    {
      return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' ||
             c == '\v';
    }

    // One file of a polyMesh: its header and a cursor on its data.
    class FoamFile
    {
    public:
      FoamFile(const std::string &path, std::string content)
          : scanner(path, std::move(content))
      {
        read_header();
      }

      internal::TextScanner scanner;
      bool                  binary       = false;
      int                   label_bytes  = 4;
      int                   scalar_bytes = 8;
      std::string           class_name;

      // OpenFOAM tokens: words, quoted strings and the single characters
      // ( ) { } ;. Comments are skipped. Empty at the end of the file.
      std::string_view
      next_token()
      {
        scanner.skip_whitespace(true);
        const std::string_view text  = scanner.text();
        const std::size_t      begin = scanner.position();
        if (scanner.at_end())
          return {};
        // A punctuation character is a token of its own.
        std::size_t end = begin + 1;
        if (text[begin] == '"')
          {
            end = text.find('"', begin + 1);
            if (end == std::string_view::npos)
              scanner.fail("a quoted string is not closed");
            ++end;
          }
        else if (!is_punctuation(text[begin]))
          while (end < text.size() && !is_blank(text[end]) &&
                 !is_punctuation(text[end]))
            ++end;
        scanner.set_position(end);
        return text.substr(begin, end - begin);
      }

      void
      expect_token(std::string_view expected, const std::string &context)
      {
        scanner.skip_whitespace(true);
        const std::size_t      begin = scanner.position();
        const std::string_view token = next_token();
        if (token != expected)
          scanner.fail_at(begin,
                          "expected '" + std::string(expected) + "' " +
                            context +
                            (token.empty() ?
                               ", found the end of the file" :
                               ", found '" + std::string(token) + "'"));
      }

      std::int64_t
      read_label(const std::string &context)
      {
        scanner.skip_whitespace(true);
        const std::size_t      begin = scanner.position();
        const std::string_view token = next_token();
        std::int64_t           value = 0;
        const auto [end, error] =
          std::from_chars(token.data(), token.data() + token.size(), value);
        if (token.empty())
          scanner.fail_at(begin, "the file ends early: expected " + context);
        if (error != std::errc() || end != token.data() + token.size())
          scanner.fail_at(begin,
                          "expected an integer (" + context + "), found '" +
                            std::string(token) + "'");
        return value;
      }

      double
      read_scalar(const std::string &context)
      {
        scanner.skip_whitespace(true);
        const std::size_t      begin = scanner.position();
        const std::string_view token = next_token();
        double                 value = 0;
        const auto [end, error] =
          std::from_chars(token.data(), token.data() + token.size(), value);
        if (token.empty())
          scanner.fail_at(begin, "the file ends early: expected " + context);
        if (error != std::errc() || end != token.data() + token.size())
          scanner.fail_at(begin,
                          "expected a number (" + context + "), found '" +
                            std::string(token) + "'");
        return value;
      }

      // A label in binary: 32 or 64 bits as the header's arch says.
      std::int64_t
      read_binary_label(const std::string &context)
      {
        if (label_bytes == 4)
          return scanner.read_binary<std::int32_t>(context);
        return scanner.read_binary<std::int64_t>(context);
      }

      // Skips to the opening character of a binary block (no comments can
      // come between the count and the data) and passes it.
      char
      open_binary_block(const std::string &context)
      {
        scanner.skip_whitespace();
        const char open = scanner.peek();
        if (open != '(' && open != '{')
          scanner.fail("expected '(' before the binary data of " + context);
        scanner.set_position(scanner.position() + 1);
        scanner.binary_mode = true;
        return open;
      }
      void
      close_binary_block(char open, const std::string &context)
      {
        const char expected = open == '(' ? ')' : '}';
        if (scanner.peek() != expected)
          scanner.fail(std::string("expected '") + expected +
                       "' after the binary data of " + context +
                       " (the count and the data disagree)");
        scanner.set_position(scanner.position() + 1);
        scanner.binary_mode = false;
      }

    private:
      void
      read_header()
      {
        scanner.skip_whitespace(true);
        const std::size_t begin = scanner.position();
        if (next_token() != "FoamFile")
          scanner.fail_at(begin,
                          "not an OpenFOAM file: expected the FoamFile header");
        expect_token("{", "after FoamFile");
        std::map<std::string, std::string> entries;
        while (true)
          {
            const std::string_view key = next_token();
            if (key == "}")
              break;
            if (key.empty())
              scanner.fail("the FoamFile header is not closed");
            std::string value;
            for (std::string_view token = next_token(); token != ";";
                 token                  = next_token())
              {
                                 if (token.empty() || token == "}")
                  scanner.fail("the header entry '" + std::string(key) +
                               "' is not ended by ';'");
                value += std::string(token);
              }
            entries[std::string(key)] = value;
          }
        const std::string format = entries["format"];
        if (format == "binary")
          binary = true;
        else if (format != "ascii")
          scanner.fail_at(begin,
                          "the header's format is '" + format +
                            "', expected ascii or binary");
        class_name = entries["class"];
        // arch "LSB;label=32;scalar=64"; absent in ASCII files and in old
        // binary ones, which then have OpenFOAM's default sizes.
        const std::string arch = entries["arch"];
        if (arch.find("MSB") != std::string::npos)
          scanner.fail_at(begin,
                          "big-endian binary files (arch " + arch +
                            ") are not supported");
        if (arch.find("label=64") != std::string::npos)
          label_bytes = 8;
        else if (arch.find("label=") != std::string::npos &&
                 arch.find("label=32") == std::string::npos)
          scanner.fail_at(begin, "unsupported label size in arch " + arch);
        if (arch.find("scalar=") != std::string::npos &&
            arch.find("scalar=64") == std::string::npos)
          scanner.fail_at(begin,
                          "unsupported scalar size in arch " + arch +
                            " (64-bit scalars only)");
      }
    };

    // The file `name` of the polyMesh directory, or its gzipped form.
    FoamFile
    open_foam_file(const filesystem::path &polymesh, const std::string &name)
    {
      const filesystem::path plain   = polymesh / name;
      const filesystem::path gzipped = polymesh / (name + ".gz");
      if (filesystem::is_regular_file(plain))
        return FoamFile(plain.string(),
                        internal::read_file_content(plain.string()));
      if (filesystem::is_regular_file(gzipped))
        return FoamFile(gzipped.string(),
                        internal::read_file_content(gzipped.string()));
      throw InputError(plain.string() + ": missing (nor " + name +
                       ".gz): a polyMesh needs points, faces, owner, "
                       "neighbour and boundary");
    }

    void
    check_end(FoamFile &file)
    {
      file.scanner.skip_whitespace(true);
      if (!file.scanner.at_end())
        file.scanner.fail("unexpected content after the list (the count and "
                          "the data disagree?)");
    }

    std::int64_t
    read_count(FoamFile &file, const std::string &what)
    {
      file.scanner.skip_whitespace(true);
      const std::size_t  begin = file.scanner.position();
      const std::int64_t count = file.read_label("the number of " + what);
      if (count < 0 || count > INT32_MAX)
        file.scanner.fail_at(begin,
                             "unsupported number of " + what + ": " +
                               std::to_string(count));
      return count;
    }

    // points: a vectorField, 3 coordinates per point.
    std::vector<double>
    read_points(FoamFile &file)
    {
      const std::int64_t n_points = read_count(file, "points");
      // At least "(0 0 0)\n" in ASCII.
      file.scanner.require_room_for(n_points, file.binary ? 24 : 8, "points");
      std::vector<double> points(3 * n_points);
      if (file.binary)
        {
          const char open = file.open_binary_block("points");
          if (open != '(')
            file.scanner.fail("points cannot be a uniform list");
          const char *bytes =
            file.scanner.take_bytes(points.size() * sizeof(double), "points");
          std::memcpy(points.data(), bytes, points.size() * sizeof(double));
          file.close_binary_block(open, "points");
        }
      else
        {
          file.expect_token("(", "to open the list of points");
          for (std::int64_t i = 0; i < n_points; ++i)
            {
              file.expect_token("(", "to open point " + std::to_string(i));
              for (int d = 0; d < 3; ++d)
                points[3 * i + d] =
                  file.read_scalar("coordinate of point " + std::to_string(i));
              file.expect_token(")", "to close point " + std::to_string(i));
            }
          file.expect_token(")", "to close the list of points");
        }
      for (std::int64_t i = 0; i < n_points; ++i)
        for (int d = 0; d < 3; ++d)
          if (!std::isfinite(points[3 * i + d]))
            file.scanner.fail_in_file("point " + std::to_string(i) +
                                      " has a coordinate that is not a finite "
                                      "number");
      check_end(file);
      return points;
    }

    // A labelList (also the uniform form N{value}); every label must lie in
    // [0, upper_bound).
    std::vector<Index>
    read_label_list(FoamFile          &file,
                    const std::string &what,
                    std::int64_t       upper_bound,
                    const std::string &bound_meaning)
    {
      const std::int64_t n_labels = read_count(file, what);
      file.scanner.skip_whitespace(true);
      // A uniform list N{value} holds one value whatever N is.
      if (file.scanner.peek() != '{')
        file.scanner.require_room_for(n_labels,
                                      file.binary ? file.label_bytes : 2,
                                      what);
      std::vector<Index> labels(n_labels);
      auto check = [&](std::int64_t value, std::int64_t entry, std::size_t at) {
        if (value < 0 || value >= upper_bound)
          file.scanner.fail_at(at,
                               what + " entry " + std::to_string(entry) +
                                 " is " + std::to_string(value) +
                                 ", outside [0, " +
                                 std::to_string(upper_bound) + ") (" +
                                 bound_meaning + ")");
        return static_cast<Index>(value);
      };
      if (file.binary)
        {
          const char open = file.open_binary_block(what);
          if (open == '{')
            {
              const std::size_t at = file.scanner.position();
              const Index value    = check(file.read_binary_label(what), 0, at);
              std::fill(labels.begin(), labels.end(), value);
            }
          else
            {
              file.scanner.require_bytes(n_labels * file.label_bytes, what);
              for (std::int64_t i = 0; i < n_labels; ++i)
                {
                  const std::size_t at = file.scanner.position();
                  labels[i] = check(file.read_binary_label(what), i, at);
                }
            }
          file.close_binary_block(open, what);
          return labels;
        }
      file.scanner.skip_whitespace(true);
      if (file.scanner.peek() == '{')
        {
          file.expect_token("{", "");
          const std::size_t at    = file.scanner.start_of_next_word();
          const Index       value = check(file.read_label(what), 0, at);
          std::fill(labels.begin(), labels.end(), value);
          file.expect_token("}", "to close the uniform list of " + what);
          return labels;
        }
      file.expect_token("(", "to open the list of " + what);
      for (std::int64_t i = 0; i < n_labels; ++i)
        {
          file.scanner.skip_whitespace(true);
          const std::size_t at = file.scanner.position();
          labels[i]            = check(file.read_label(what), i, at);
        }
      file.expect_token(")", "to close the list of " + what);
      return labels;
    }

    struct Faces
    {
      std::vector<Index> offsets{0};
      std::vector<Index> vertices;
      Index
      size() const
      {
        return static_cast<Index>(offsets.size() - 1);
      }
    };

    Faces
    read_faces(FoamFile &file, Index n_points)
    {
      Faces             faces;
      const std::string point_bound =
        "the mesh has " + std::to_string(n_points) + " points";
      if (file.class_name == "faceCompactList")
        {
          // Offsets into the vertex list, then the vertex list.
          faces.offsets =
            read_label_list(file, "face offsets", INT32_MAX, "label range");
          faces.vertices =
            read_label_list(file, "face vertices", n_points, point_bound);
          if (faces.offsets.empty() || faces.offsets.front() != 0 ||
              faces.offsets.back() != static_cast<Index>(faces.vertices.size()))
            file.scanner.fail_in_file(
              "the face offsets do not start at 0 and end at the number of "
              "face vertices (" +
              std::to_string(faces.vertices.size()) + ")");
        }
      else if (file.class_name == "faceList" && !file.binary)
        {
          const std::int64_t n_faces = read_count(file, "faces");
          file.scanner.require_room_for(n_faces, 9, "faces"); // "3(0 1 2)\n"
          faces.offsets.reserve(n_faces + 1);
          file.expect_token("(", "to open the list of faces");
          for (std::int64_t f = 0; f < n_faces; ++f)
            {
              const std::size_t  at        = file.scanner.start_of_next_word();
              const std::int64_t n_corners = file.read_label("face size");
              if (n_corners < 3 || n_corners > 100000)
                file.scanner.fail_at(at,
                                     "face " + std::to_string(f) + " has " +
                                       std::to_string(n_corners) +
                                       " vertices (at least 3 needed)");
              file.expect_token("(", "to open face " + std::to_string(f));
              for (std::int64_t k = 0; k < n_corners; ++k)
                {
                  const std::size_t vertex_at =
                    file.scanner.start_of_next_word();
                  const std::int64_t vertex = file.read_label("face vertex");
                  if (vertex < 0 || vertex >= n_points)
                    file.scanner.fail_at(vertex_at,
                                         "face " + std::to_string(f) +
                                           " refers to point " +
                                           std::to_string(vertex) + ", but " +
                                           point_bound);
                  faces.vertices.push_back(static_cast<Index>(vertex));
                }
              file.expect_token(")", "to close face " + std::to_string(f));
              faces.offsets.push_back(
                static_cast<Index>(faces.vertices.size()));
            }
          file.expect_token(")", "to close the list of faces");
        }
      else
        file.scanner.fail_in_file("faces of class '" + file.class_name +
                                  "' in " + (file.binary ? "binary" : "ascii") +
                                  " are not supported (faceCompactList, or "
                                  "faceList in ascii)");
      for (Index f = 0; f < faces.size(); ++f)
        if (faces.offsets[f + 1] - faces.offsets[f] < 3)
          file.scanner.fail_in_file(
            "face " + std::to_string(f) + " has " +
            std::to_string(faces.offsets[f + 1] - faces.offsets[f]) +
            " vertices (at least 3 needed, offsets "
            "must increase)");
      check_end(file);
      return faces;
    }

    struct Patch
    {
      std::string name;
      std::string type;
      Index       n_faces    = -1;
      Index       start_face = -1;
    };

    std::vector<Patch>
    read_boundary(FoamFile &file)
    {
      const std::int64_t n_patches = read_count(file, "patches");
      std::vector<Patch> patches;
      file.expect_token("(", "to open the list of patches");
      for (std::int64_t p = 0; p < n_patches; ++p)
        {
          Patch             patch;
          const std::size_t patch_at = file.scanner.start_of_next_word();
          patch.name                 = std::string(file.next_token());
          file.expect_token("{", "after the patch name '" + patch.name + "'");
          // Entries `key value...;`; values may hold lists such as
          // inGroups 1(wall); only type, nFaces and startFace matter here.
          while (true)
            {
              const std::size_t      key_at = file.scanner.start_of_next_word();
              const std::string_view key    = file.next_token();
              if (key == "}")
                break;
              if (key.empty())
                file.scanner.fail_at(patch_at,
                                     "patch '" + patch.name +
                                       "' is not closed");
              std::vector<std::string> value;
              int                      depth = 0;
              for (std::string_view token = file.next_token();
                   depth > 0 || token != ";";
                   token = file.next_token())
                {
                  if (token.empty())
                    file.scanner.fail_at(key_at,
                                         "entry '" + std::string(key) +
                                           "' of patch '" + patch.name +
                                           "' is not ended by ';'");
                  depth += (token == "(" || token == "{");
                  depth -= (token == ")" || token == "}");
                  value.emplace_back(token);
                }
              auto single_label = [&]() {
                std::int64_t number = -1;
                if (value.size() == 1)
                  {
                    const auto [end, error] =
                      std::from_chars(value[0].data(),
                                      value[0].data() + value[0].size(),
                                      number);
                    if (error != std::errc() ||
                        end != value[0].data() + value[0].size())
                      number = -1;
                  }
                if (number < 0 || number > INT32_MAX)
                  file.scanner.fail_at(key_at,
                                       "patch '" + patch.name +
                                         "': " + std::string(key) +
                                         " must be a non-negative integer");
                return static_cast<Index>(number);
              };
              if (key == "type" && value.size() == 1)
                patch.type = value[0];
              else if (key == "nFaces")
                patch.n_faces = single_label();
              else if (key == "startFace")
                patch.start_face = single_label();
            }
          if (patch.type.empty() || patch.n_faces < 0 || patch.start_face < 0)
            file.scanner.fail_at(patch_at,
                                 "patch '" + patch.name +
                                   "' lacks type, nFaces or startFace");
          patches.push_back(std::move(patch));
        }
      file.expect_token(")", "to close the list of patches");
      check_end(file);
      return patches;
    }

    filesystem::path
    find_polymesh_directory(const std::string &path)
    {
      const filesystem::path directory(path);
      if (filesystem::is_directory(directory / "constant" / "polyMesh"))
        return directory / "constant" / "polyMesh";
      if (filesystem::is_regular_file(directory / "faces") ||
          filesystem::is_regular_file(directory / "faces.gz"))
        return directory;
      if (!filesystem::exists(directory))
        throw InputError(path + ": no such file or directory");
      throw InputError(path +
                       ": not an OpenFOAM case (no constant/polyMesh) nor a "
                       "polyMesh directory (no faces file)");
    }

    // Area vector of a planar polygon (Newell's formula): its length is the
    // area, its direction the normal given by the right-hand rule.
    std::array<double, 3>
    area_vector(const std::vector<double> &points,
                const Index               *vertices,
                Index                      n_vertices)
    {
      std::array<double, 3> area{};
      for (Index k = 0; k < n_vertices; ++k)
        {
          const double *p = &points[3 * vertices[k]];
          const double *q = &points[3 * vertices[(k + 1) % n_vertices]];
          area[0] += 0.5 * (p[1] * q[2] - p[2] * q[1]);
          area[1] += 0.5 * (p[2] * q[0] - p[0] * q[2]);
          area[2] += 0.5 * (p[0] * q[1] - p[1] * q[0]);
        }
      return area;
    }

    double
    norm(const std::array<double, 3> &v)
    {
      return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    }

    std::string
    format_vector(const std::array<double, 3> &v)
    {
      char buffer[96];
      std::snprintf(
        buffer, sizeof buffer, "(%.6g %.6g %.6g)", v[0], v[1], v[2]);
      return buffer;
    }

    struct RawMesh
    {
      std::string         name; // the path given by the caller
      filesystem::path    polymesh;
      std::vector<double> points;
      Faces               faces;
      std::vector<Index>  owner;
      std::vector<Index>  neighbour;
      std::vector<Patch>  patches;
      Index               n_cells = 0;
    };

    PolyhedralMesh
    build_3d(const RawMesh &raw)
    {
      PolyhedralMesh mesh;
      mesh.dim           = 3;
      mesh.name          = raw.name;
      mesh.points        = raw.points;
      mesh.face_offsets  = raw.faces.offsets;
      mesh.face_vertices = raw.faces.vertices;
      mesh.cell_offsets.assign(raw.n_cells + 1, 0);
      for (const Index cell : raw.owner)
        ++mesh.cell_offsets[cell + 1];
      for (const Index cell : raw.neighbour)
        ++mesh.cell_offsets[cell + 1];
      for (Index c = 0; c < raw.n_cells; ++c)
        {
          const Index n_faces = mesh.cell_offsets[c + 1];
          if (n_faces < 4)
            throw InputError((raw.polymesh / "owner").string() + ": cell " +
                             std::to_string(c) + " has " +
                             std::to_string(n_faces) +
                             " faces in owner and neighbour (a polyhedron "
                             "needs at least 4)");
          mesh.cell_offsets[c + 1] += mesh.cell_offsets[c];
        }
      mesh.cell_faces.resize(mesh.cell_offsets.back());
      std::vector<Index> fill(mesh.cell_offsets.begin(),
                              mesh.cell_offsets.end() - 1);
      for (Index f = 0; f < static_cast<Index>(raw.owner.size()); ++f)
        mesh.cell_faces[fill[raw.owner[f]]++] = f;
      for (Index f = 0; f < static_cast<Index>(raw.neighbour.size()); ++f)
        mesh.cell_faces[fill[raw.neighbour[f]]++] = f;
      return mesh;
    }

    PolyhedralMesh
    build_2d(const RawMesh &raw)
    {
      const std::string where = raw.polymesh.string();
      const std::string force3d_hint =
        " (read it with OpenFoamMode::force3d to keep it 3D)";

      double z_min = INFINITY, z_max = -INFINITY;
      for (std::size_t i = 0; i < raw.points.size(); i += 3)
        {
          z_min = std::min(z_min, raw.points[i + 2]);
          z_max = std::max(z_max, raw.points[i + 2]);
        }
      const double thickness       = z_max - z_min;
      const double tolerance       = 1e-8 * thickness;
      const double angle_tolerance = 1e-8;

      // Plane of a face: 0 for z = z_min, 1 for z = z_max, -1 for neither.
      auto plane_of = [&](Index f) {
        int plane = -1;
        for (Index k = raw.faces.offsets[f]; k < raw.faces.offsets[f + 1]; ++k)
          {
            const double z    = raw.points[3 * raw.faces.vertices[k] + 2];
            const int    here = std::abs(z - z_min) <= tolerance ? 0 :
                                std::abs(z - z_max) <= tolerance ? 1 :
                                                                   -1;
            if (here < 0 || (plane >= 0 && here != plane))
              return -1;
            plane = here;
          }
        return plane;
      };
      auto face_area = [&](Index f) {
        return area_vector(raw.points,
                           raw.faces.vertices.data() + raw.faces.offsets[f],
                           raw.faces.offsets[f + 1] - raw.faces.offsets[f]);
      };

      const Index       n_faces = raw.faces.size();
      std::vector<bool> on_empty_patch(n_faces, false);
      // The face of every cell on each plane.
      std::vector<std::array<Index, 2>> plane_face(raw.n_cells, {-1, -1});
      std::vector<std::array<int, 2>>   plane_count(raw.n_cells, {0, 0});
      for (const Patch &patch : raw.patches)
        {
          if (patch.type != "empty")
            continue;
          for (Index f = patch.start_face; f < patch.start_face + patch.n_faces;
               ++f)
            {
              on_empty_patch[f]                = true;
              const std::array<double, 3> area = face_area(f);
              if (std::abs(area[2]) < (1 - angle_tolerance) * norm(area))
                throw InputError(where + ": face " + std::to_string(f) +
                                 " of the empty patch '" + patch.name +
                                 "' has the normal " + format_vector(area) +
                                 ": a 2D mesh must lie in the x-y plane, its "
                                 "empty patches normal to z" +
                                 force3d_hint);
              const int plane = plane_of(f);
              if (plane < 0)
                throw InputError(
                  where + ": face " + std::to_string(f) +
                  " of the empty patch '" + patch.name +
                  "' lies neither on z = " + std::to_string(z_min) +
                  " nor on z = " + std::to_string(z_max) +
                  ": the mesh is not one cell thick" + force3d_hint);
              const Index cell = raw.owner[f];
              ++plane_count[cell][plane];
              plane_face[cell][plane] = f;
            }
        }
      for (Index c = 0; c < raw.n_cells; ++c)
        if (plane_count[c][0] != 1 || plane_count[c][1] != 1)
          throw InputError(
            where + ": cell " + std::to_string(c) + " has " +
            std::to_string(plane_count[c][0]) +
            " face(s) of empty patches on z = " + std::to_string(z_min) +
            " and " + std::to_string(plane_count[c][1]) +
            " on z = " + std::to_string(z_max) +
            " (1 each expected): the mesh is not one cell "
            "thick" +
            force3d_hint);
      for (Index f = 0; f < n_faces; ++f)
        {
          if (on_empty_patch[f])
            continue;
          const std::array<double, 3> area = face_area(f);
          if (std::abs(area[2]) > angle_tolerance * norm(area))
            throw InputError(where + ": face " + std::to_string(f) +
                             " is not on an empty patch but not parallel to z "
                             "either (normal " +
                             format_vector(area) +
                             "): the mesh is not an extrusion in z" +
                             force3d_hint);
        }

      PolyhedralMesh mesh;
      mesh.dim          = 2;
      mesh.name         = raw.name;
      mesh.cell_offsets = {0};
      std::vector<Index> point_2d(raw.points.size() / 3, -1);
      for (Index c = 0; c < raw.n_cells; ++c)
        {
          const Index  f     = plane_face[c][0];
          const Index *begin = raw.faces.vertices.data() + raw.faces.offsets[f];
          const Index  n     = raw.faces.offsets[f + 1] - raw.faces.offsets[f];
          const double signed_area = face_area(f)[2];
          if (signed_area == 0.0)
            throw InputError(
              where + ": cell " + std::to_string(c) +
              " has a face of zero area on z = " + std::to_string(z_min));
          for (Index k = 0; k < n; ++k)
            {
              // Counter-clockwise seen from +z: reverse a loop whose normal
              // points down (outward normals of back faces do).
              const Index vertex =
                signed_area > 0 ? begin[k] : begin[n - 1 - k];
              if (point_2d[vertex] < 0)
                {
                  point_2d[vertex] = static_cast<Index>(mesh.points.size() / 2);
                  mesh.points.push_back(raw.points[3 * vertex]);
                  mesh.points.push_back(raw.points[3 * vertex + 1]);
                }
              mesh.cell_vertices.push_back(point_2d[vertex]);
            }
          mesh.cell_offsets.push_back(
            static_cast<Index>(mesh.cell_vertices.size()));
        }
      return mesh;
    }
  } // namespace

  PolyhedralMesh
  read_openfoam(const std::string &case_or_polymesh_directory,
                OpenFoamMode       mode)
  {
    RawMesh raw;
    raw.name     = case_or_polymesh_directory;
    raw.polymesh = find_polymesh_directory(case_or_polymesh_directory);

    {
      FoamFile file = open_foam_file(raw.polymesh, "points");
      raw.points    = read_points(file);
    }
    const auto n_points = static_cast<Index>(raw.points.size() / 3);
    {
      FoamFile file = open_foam_file(raw.polymesh, "faces");
      raw.faces     = read_faces(file, n_points);
    }
    const Index n_faces = raw.faces.size();
    // A mesh has fewer cells than faces: a larger cell index is corrupt.
    const std::string cell_bound =
      "a cell index, below the number of faces " + std::to_string(n_faces);
    {
      FoamFile file = open_foam_file(raw.polymesh, "owner");
      raw.owner     = read_label_list(file, "owner", n_faces, cell_bound);
      check_end(file);
      if (static_cast<Index>(raw.owner.size()) != n_faces)
        file.scanner.fail_in_file(
          "owner has " + std::to_string(raw.owner.size()) +
          " entries, but there are " + std::to_string(n_faces) + " faces");
    }
    {
      FoamFile file = open_foam_file(raw.polymesh, "neighbour");
      raw.neighbour = read_label_list(file, "neighbour", n_faces, cell_bound);
      check_end(file);
      if (static_cast<Index>(raw.neighbour.size()) > n_faces)
        file.scanner.fail_in_file(
          "neighbour has " + std::to_string(raw.neighbour.size()) +
          " entries, more than the " + std::to_string(n_faces) + " faces");
    }
    const auto n_internal_faces = static_cast<Index>(raw.neighbour.size());
    {
      FoamFile file = open_foam_file(raw.polymesh, "boundary");
      raw.patches   = read_boundary(file);
      for (const Patch &patch : raw.patches)
        if (patch.start_face < n_internal_faces ||
            patch.start_face + static_cast<std::int64_t>(patch.n_faces) >
              n_faces)
          file.scanner.fail_in_file("patch '" + patch.name + "' (startFace " +
                                    std::to_string(patch.start_face) +
                                    ", nFaces " +
                                    std::to_string(patch.n_faces) +
                                    ") lies outside the boundary faces [" +
                                    std::to_string(n_internal_faces) + ", " +
                                    std::to_string(n_faces) + ")");
    }
    for (const Index cell : raw.owner)
      raw.n_cells = std::max(raw.n_cells, cell + 1);
    for (const Index cell : raw.neighbour)
      raw.n_cells = std::max(raw.n_cells, cell + 1);
    if (raw.n_cells == 0)
      throw InputError(raw.polymesh.string() + ": the mesh has no cells");

    bool has_empty_faces = false;
    for (const Patch &patch : raw.patches)
      has_empty_faces |= patch.type == "empty" && patch.n_faces > 0;
    if (mode == OpenFoamMode::automatic && has_empty_faces)
      return build_2d(raw);
    return build_3d(raw);
  }

  MeshFormat
  detect_mesh_format(const std::string &path)
  {
    const filesystem::path file(path);
    if (file.extension() == ".msh")
      {
        if (!filesystem::is_regular_file(file))
          throw InputError(path + ": no such gmsh file");
        return MeshFormat::gmsh;
      }
    if (filesystem::is_directory(file))
      {
        find_polymesh_directory(path);
        return MeshFormat::openfoam;
      }
    if (!filesystem::exists(file))
      throw InputError(path + ": no such file or directory");
    throw InputError(path +
                     ": not a mesh this tool reads (a gmsh .msh file or an "
                     "OpenFOAM case or polyMesh directory)");
  }
} // namespace fsci::transfer::io
