// The record format and the command line of the benchmark executables:
// run_bench.sh and merge_results.py rely on both.
#include "transfer_lib/bench/command_line.hpp"
#include "transfer_lib/bench/json_line.hpp"

#include <cstdint>
#include <gtest/gtest.h>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

using namespace fsci::transfer::bench;

TEST(JsonLine, WritesOneFlatObjectWithEscapedStringsAndNullForNonFinite)
{
  JsonLine line;
  line.add("case", "cube \"m16\"")
    .add("threads", 2)
    .add("pairs", std::int64_t{1093096})
    .add("us_per_pair", 0.75)
    .add("speedup", std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(line.str(),
            "{\"case\": \"cube \\\"m16\\\"\", \"threads\": 2, "
            "\"pairs\": 1093096, \"us_per_pair\": 0.75, \"speedup\": null}");
  EXPECT_EQ(JsonLine().str(), "{}");
}

namespace
{
  // argv as main() receives it.
  struct Arguments
  {
    explicit Arguments(std::vector<std::string> words)
        : words(std::move(words))
    {
      for (auto &word : this->words)
        pointers.push_back(word.data());
    }
    int
    argc()
    {
      return static_cast<int>(pointers.size());
    }
    char **
    argv()
    {
      return pointers.data();
    }
    std::vector<std::string> words;
    std::vector<char *>      pointers;
  };

  std::string
  error_of(std::vector<std::string> words)
  {
    Arguments arguments(std::move(words));
    try
      {
        const CommandLine command_line(arguments.argc(),
                                       arguments.argv(),
                                       {"--subdivisions", "--threads"});
        command_line.positive("--subdivisions", 1);
        command_line.positive_list("--threads", {1});
      }
    catch (const std::invalid_argument &error)
      {
        return error.what();
      }
    return "";
  }
} // namespace

TEST(CommandLine, ReadsPositiveIntegersAndListsWithDefaults)
{
  Arguments arguments({"bench", "--threads", "1,2,4", "--subdivisions", "24"});
  const CommandLine command_line(arguments.argc(),
                                 arguments.argv(),
                                 {"--subdivisions", "--threads", "--repeats"});
  EXPECT_EQ(command_line.positive("--subdivisions", 16), 24);
  EXPECT_EQ(command_line.positive("--repeats", 3), 3);
  EXPECT_EQ(command_line.positive_list("--threads", {1}),
            (std::vector<int>{1, 2, 4}));
}

TEST(CommandLine, NamesTheOffendingOptionOrValue)
{
  EXPECT_EQ(error_of({"bench", "--subdivision", "16"}),
            "unknown option '--subdivision' (known: --subdivisions, "
            "--threads)");
  EXPECT_EQ(error_of({"bench", "--subdivisions"}),
            "option --subdivisions needs a value");
  EXPECT_EQ(error_of({"bench", "--subdivisions", "16x"}),
            "option --subdivisions needs a positive integer, got '16x'");
  EXPECT_EQ(error_of({"bench", "--subdivisions", "0"}),
            "option --subdivisions needs a positive integer, got '0'");
  EXPECT_EQ(error_of({"bench", "--threads", "1,,2"}),
            "option --threads needs a positive integer, got ''");
  EXPECT_EQ(error_of({"bench", "--subdivisions", "16"}), "");
}
