#include "solid_dealii/run_summary.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace fsci::solid
{
  namespace
  {
    std::string
    quoted(const std::string &text)
    {
      std::string result = "\"";
      for (const char character : text)
        switch (character)
          {
            case '"':
              result += "\\\"";
              break;
            case '\\':
              result += "\\\\";
              break;
            case '\n':
              result += "\\n";
              break;
            default:
              if (static_cast<unsigned char>(character) < 0x20)
                result += ' ';
              else
                result += character;
          }
      return result + "\"";
    }

    // JSON has no NaN or infinity: a non-finite value is written as null,
    // which the pipeline reads as "not measured".
    std::string
    number(const double value)
    {
      if (!std::isfinite(value))
        return "null";
      std::ostringstream stream;
      stream << std::setprecision(std::numeric_limits<double>::max_digits10)
             << value;
      return stream.str();
    }
  } // namespace


  void
  RunSummary::set_unstable(const std::string &why)
  {
    if (reason.empty())
      reason = why.empty() ? std::string("unstable (no reason given)") : why;
  }


  void
  RunSummary::record_step(const double time, const unsigned int iterations)
  {
    time_reached = time;
    newton_iterations.push_back(iterations);
  }


  void
  RunSummary::set_value(const std::string &name, const double value)
  {
    values[name] = value;
  }


  std::string
  RunSummary::to_json() const
  {
    std::ostringstream json;
    json << "{\n  \"stable\": " << (stable() ? "true" : "false")
         << ",\n  \"reason\": " << quoted(reason)
         << ",\n  \"steps_completed\": " << newton_iterations.size()
         << ",\n  \"time_reached\": " << number(time_reached)
         << ",\n  \"wall_time_seconds\": " << number(wall_time_seconds)
         << ",\n  \"newton_iterations\": [";
    for (std::size_t i = 0; i < newton_iterations.size(); ++i)
      json << (i == 0 ? "" : ", ") << newton_iterations[i];
    json << "],\n  \"values\": {";
    bool first = true;
    for (const auto &[name, value] : values)
      {
        json << (first ? "\n    " : ",\n    ") << quoted(name) << ": "
             << number(value);
        first = false;
      }
    json << (values.empty() ? "}" : "\n  }") << "\n}\n";
    return json.str();
  }


  void
  RunSummary::write(const std::string &file_name, MPI_Comm communicator) const
  {
    int rank = 0;
    MPI_Comm_rank(communicator, &rank);
    if (rank == 0)
      {
        const std::filesystem::path path(file_name);
        if (path.has_parent_path())
          std::filesystem::create_directories(path.parent_path());
        std::ofstream file(path);
        file << to_json();
        if (!file)
          throw std::runtime_error("cannot write the run summary '" +
                                   file_name + "'");
      }
    MPI_Barrier(communicator);
  }
} // namespace fsci::solid
