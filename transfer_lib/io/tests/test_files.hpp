// Helpers of the io/ tests: fixture paths, scratch copies of fixtures with
// deliberate damage, and checks of error messages.
#pragma once

#include "transfer_lib/mesh/mesh.hpp"

#include <filesystem>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <iterator>
#include <numeric>
#include <string>
#include <vector>

namespace fsci::transfer::io::test
{
  // The tests run in transfer_lib/io (see fsci_transfer_test).
  inline std::string
  fixture(const std::string &relative_path)
  {
    return "tests/data/" + relative_path;
  }

  inline std::string
  read_text(const std::string &path)
  {
    std::ifstream file(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(file), {});
  }

  // A fresh scratch path for one test.
  inline std::filesystem::path
  scratch_path(const std::string &name)
  {
    const auto *test = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::filesystem::path path =
      std::filesystem::path(::testing::TempDir()) /
      (std::string("fsci_io_") + test->test_suite_name() + "_" + test->name() +
       "_" + name);
    std::filesystem::remove_all(path);
    return path;
  }

  inline std::string
  write_scratch_file(const std::string &name, const std::string &content)
  {
    const auto    path = scratch_path(name);
    std::ofstream file(path, std::ios::binary);
    file << content;
    return path.string();
  }

  // Runs `read`, which must throw InputError whose message contains every one
  // of `fragments`.
  inline void
  expect_input_error(const std::function<void()>    &read,
                     const std::vector<std::string> &fragments)
  {
    try
      {
        read();
        ADD_FAILURE() << "no InputError thrown";
      }
    catch (const InputError &error)
      {
        const std::string message = error.what();
        for (const auto &fragment : fragments)
          EXPECT_NE(message.find(fragment), std::string::npos)
            << "message \"" << message << "\" lacks \"" << fragment << "\"";
      }
  }

  template <typename Mesh>
  double
  total_measure(const Mesh &mesh)
  {
    const std::vector<double> measures = cell_measures(mesh);
    return std::accumulate(measures.begin(), measures.end(), 0.0);
  }
} // namespace fsci::transfer::io::test
