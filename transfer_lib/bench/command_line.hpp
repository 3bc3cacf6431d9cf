// "--option value" command lines of the benchmark executables. Every value is
// a positive integer or a comma-separated list of them; an unknown option or
// a malformed value is an error that names it.
#pragma once

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace fsci::transfer::bench
{
  class CommandLine
  {
  public:
    CommandLine(const int                       argc,
                char                          **argv,
                const std::vector<std::string> &known_options)
    {
      for (int i = 1; i < argc; ++i)
        {
          const std::string option = argv[i];
          bool              known  = false;
          for (const auto &name : known_options)
            known = known || name == option;
          if (!known)
            {
              std::string list;
              for (const auto &name : known_options)
                list += (list.empty() ? "" : ", ") + name;
              throw std::invalid_argument("unknown option '" + option +
                                          "' (known: " + list + ")");
            }
          if (i + 1 >= argc)
            throw std::invalid_argument("option " + option + " needs a value");
          values[option] = argv[++i];
        }
    }

    int
    positive(const std::string &option, const int default_value) const
    {
      const auto found = values.find(option);
      return found == values.end() ? default_value :
                                     parse_positive(option, found->second);
    }

    std::vector<int>
    positive_list(const std::string      &option,
                  const std::vector<int> &default_value) const
    {
      const auto found = values.find(option);
      if (found == values.end())
        return default_value;
      std::vector<int>   list;
      const std::string &text  = found->second;
      std::size_t        start = 0;
      while (start <= text.size())
        {
          const std::size_t comma =
            std::min(text.find(',', start), text.size());
          list.push_back(
            parse_positive(option, text.substr(start, comma - start)));
          start = comma + 1;
        }
      return list;
    }

  private:
    static int
    parse_positive(const std::string &option, const std::string &text)
    {
      std::size_t used  = 0;
      int         value = 0;
      try
        {
          value = std::stoi(text, &used);
        }
      catch (const std::exception &)
        {
          used = 0;
        }
      if (used != text.size() || value <= 0)
        throw std::invalid_argument(
          "option " + option + " needs a positive integer, got '" + text + "'");
      return value;
    }

    std::map<std::string, std::string> values;
  };
} // namespace fsci::transfer::bench
