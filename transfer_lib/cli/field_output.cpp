#include "transfer_lib/cli/field_output.hpp"

#include <filesystem>
#include <fstream>
#include <hdf5.h>

namespace fsci::transfer::cli
{
  namespace
  {
    // XDMF topology type ids of the Mixed topology.
    constexpr std::int64_t xdmf_polygon    = 3;
    constexpr std::int64_t xdmf_polyhedron = 16;

    std::int64_t
    xdmf_type_of(CellType type)
    {
      switch (type)
        {
          case CellType::triangle:
            return 4;
          case CellType::quadrilateral:
            return 5;
          case CellType::tetrahedron:
            return 6;
          case CellType::prism:
            return 8;
          case CellType::hexahedron:
            return 9;
        }
      return 0;
    }

    std::vector<double>
    points_in_3d(const std::vector<double> &points, int dim)
    {
      if (dim == 3)
        return points;
      std::vector<double> padded;
      padded.reserve(points.size() / 2 * 3);
      for (std::size_t i = 0; i < points.size(); i += 2)
        padded.insert(padded.end(), {points[i], points[i + 1], 0.0});
      return padded;
    }

    // Owns an HDF5 identifier and closes it with the matching function.
    class Handle
    {
    public:
      Handle(hid_t id, herr_t (*close)(hid_t), const std::string &what)
          : id(id)
          , close(close)
      {
        if (id < 0)
          throw InputError(what);
      }
      Handle(const Handle &) = delete;
      Handle &
      operator=(const Handle &) = delete;
      ~Handle()
      {
        close(id);
      }
      operator hid_t() const
      {
        return id;
      }

    private:
      hid_t id;
      herr_t (*close)(hid_t);
    };

    void
    write_dataset(hid_t              group,
                  const std::string &name,
                  hid_t              memory_type,
                  const void        *data,
                  hsize_t            rows,
                  hsize_t            columns,
                  const std::string &file)
    {
      const hsize_t     dimensions[2] = {rows, columns};
      const std::string what = file + ": cannot write the dataset " + name;
      Handle space(H5Screate_simple(columns == 1 ? 1 : 2, dimensions, nullptr),
                   H5Sclose,
                   what);
      Handle dataset(H5Dcreate2(group,
                                name.c_str(),
                                memory_type,
                                space,
                                H5P_DEFAULT,
                                H5P_DEFAULT,
                                H5P_DEFAULT),
                     H5Dclose,
                     what);
      if (rows > 0 &&
          H5Dwrite(dataset, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) <
            0)
        throw InputError(what);
    }

    std::string
    hdf5_item(const std::string &file_name,
              const std::string &dataset,
              const std::string &dimensions,
              const std::string &number_type)
    {
      return "        <DataItem Dimensions=\"" + dimensions +
             "\" NumberType=\"" + number_type +
             "\" Precision=\"8\" Format=\"HDF\">" + file_name + ":" + dataset +
             "</DataItem>\n";
    }
  } // namespace

  MeshFields
  describe_mesh(const std::string &group, const FiniteElementMesh &mesh)
  {
    MeshFields result;
    result.group   = group;
    result.points  = points_in_3d(mesh.points, mesh.dim);
    result.n_cells = mesh.n_cells();
    for (Index c = 0; c < mesh.n_cells(); ++c)
      {
        result.cells.push_back(xdmf_type_of(mesh.cell_types[c]));
        result.cells.insert(result.cells.end(),
                            mesh.cell_nodes.begin() + mesh.cell_offsets[c],
                            mesh.cell_nodes.begin() + mesh.cell_offsets[c + 1]);
      }
    return result;
  }

  MeshFields
  describe_mesh(const std::string &group, const PolyhedralMesh &mesh)
  {
    MeshFields result;
    result.group   = group;
    result.points  = points_in_3d(mesh.points, mesh.dim);
    result.n_cells = mesh.n_cells();
    for (Index c = 0; c < mesh.n_cells(); ++c)
      {
        const Index begin = mesh.cell_offsets[c],
                    end   = mesh.cell_offsets[c + 1];
        if (mesh.dim == 2)
          {
            result.cells.insert(result.cells.end(),
                                {xdmf_polygon, end - begin});
            result.cells.insert(result.cells.end(),
                                mesh.cell_vertices.begin() + begin,
                                mesh.cell_vertices.begin() + end);
            continue;
          }
        result.cells.insert(result.cells.end(), {xdmf_polyhedron, end - begin});
        for (Index k = begin; k < end; ++k)
          {
            const Index face  = mesh.cell_faces[k];
            const Index first = mesh.face_offsets[face];
            const Index last  = mesh.face_offsets[face + 1];
            result.cells.push_back(last - first);
            result.cells.insert(result.cells.end(),
                                mesh.face_vertices.begin() + first,
                                mesh.face_vertices.begin() + last);
          }
      }
    return result;
  }

  std::string
  xdmf_path_of(const std::string &hdf5_path)
  {
    return std::filesystem::path(hdf5_path).replace_extension(".xdmf").string();
  }

  void
  write_fields(const std::string             &hdf5_path,
               const std::vector<MeshFields> &meshes)
  {
    // Errors are reported by the exceptions below, not by HDF5's printing.
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    {
      Handle file(
        H5Fcreate(hdf5_path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
        H5Fclose,
        hdf5_path + ": cannot create the HDF5 file");
      for (const MeshFields &mesh : meshes)
        {
          Handle group(H5Gcreate2(file,
                                  mesh.group.c_str(),
                                  H5P_DEFAULT,
                                  H5P_DEFAULT,
                                  H5P_DEFAULT),
                       H5Gclose,
                       hdf5_path + ": cannot create the group " + mesh.group);
          write_dataset(group,
                        "points",
                        H5T_NATIVE_DOUBLE,
                        mesh.points.data(),
                        mesh.points.size() / 3,
                        3,
                        hdf5_path);
          write_dataset(group,
                        "cells",
                        H5T_NATIVE_INT64,
                        mesh.cells.data(),
                        mesh.cells.size(),
                        1,
                        hdf5_path);
          for (const auto &field : mesh.fields)
            write_dataset(group,
                          field.name,
                          H5T_NATIVE_DOUBLE,
                          field.values.data(),
                          field.values.size(),
                          1,
                          hdf5_path);
        }
    }

    const std::string file_name =
      std::filesystem::path(hdf5_path).filename().string();
    std::string xdmf = "<?xml version=\"1.0\" ?>\n"
                       "<Xdmf Version=\"3.0\">\n"
                       "  <Domain>\n";
    for (const MeshFields &mesh : meshes)
      {
        const std::string prefix   = "/" + mesh.group + "/";
        const std::string n_points = std::to_string(mesh.points.size() / 3);
        xdmf += "    <Grid Name=\"" + mesh.group + "\" GridType=\"Uniform\">\n";
        xdmf += "      <Topology TopologyType=\"Mixed\" NumberOfElements=\"" +
                std::to_string(mesh.n_cells) + "\">\n";
        xdmf += hdf5_item(file_name,
                          prefix + "cells",
                          std::to_string(mesh.cells.size()),
                          "Int");
        xdmf += "      </Topology>\n";
        xdmf += "      <Geometry GeometryType=\"XYZ\">\n";
        xdmf +=
          hdf5_item(file_name, prefix + "points", n_points + " 3", "Float");
        xdmf += "      </Geometry>\n";
        for (const auto &field : mesh.fields)
          {
            xdmf += "      <Attribute Name=\"" + field.name +
                    "\" AttributeType=\"Scalar\" Center=\"" +
                    (field.nodal ? "Node" : "Cell") + "\">\n";
            xdmf += hdf5_item(file_name,
                              prefix + field.name,
                              std::to_string(field.values.size()),
                              "Float");
            xdmf += "      </Attribute>\n";
          }
        xdmf += "    </Grid>\n";
      }
    xdmf += "  </Domain>\n</Xdmf>\n";

    const std::string xdmf_path = xdmf_path_of(hdf5_path);
    std::ofstream     out(xdmf_path);
    out << xdmf;
    if (!out)
      throw InputError(xdmf_path + ": cannot write the XDMF file");
  }
} // namespace fsci::transfer::cli
