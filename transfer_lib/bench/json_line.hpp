// One flat JSON object on one line: the record format both benchmark
// executables print and run_bench.sh merges into results/bench/transfer.jsonl.
#pragma once

#include <cmath>
#include <cstdint>
#include <iomanip>
#include <sstream>
#include <string>

namespace fsci::transfer::bench
{
  class JsonLine
  {
  public:
    JsonLine &
    add(const std::string &key, const std::string &value)
    {
      begin_key(key);
      text << '"';
      for (const char character : value)
        {
          if (character == '"' || character == '\\')
            text << '\\';
          text << character;
        }
      text << '"';
      return *this;
    }
    JsonLine &
    add(const std::string &key, const char *value)
    {
      return add(key, std::string(value));
    }
    JsonLine &
    add(const std::string &key, const double value)
    {
      begin_key(key);
      // JSON has no NaN or infinity: a figure that could not be measured is
      // null, which the merge script prints as "n/a".
      if (std::isfinite(value))
        text << std::setprecision(6) << value;
      else
        text << "null";
      return *this;
    }
    JsonLine &
    add(const std::string &key, const std::int64_t value)
    {
      begin_key(key);
      text << value;
      return *this;
    }
    JsonLine &
    add(const std::string &key, const int value)
    {
      return add(key, static_cast<std::int64_t>(value));
    }
    std::string
    str() const
    {
      return text.str() + (empty ? "{}" : "}");
    }

  private:
    void
    begin_key(const std::string &key)
    {
      text << (empty ? "{" : ", ") << '"' << key << "\": ";
      empty = false;
    }

    std::ostringstream text;
    bool               empty = true;
  };
} // namespace fsci::transfer::bench
