// A JSON object built member by member, in insertion order: metrics.json has
// a fixed key order that people read.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace fsci::transfer::cli
{
  // Encoded JSON values. A number that is not finite becomes null (JSON has no
  // NaN), so a metric that cannot be computed reads as missing.
  std::string
  json_number(double value);
  std::string
  json_integer(std::int64_t value);
  std::string
  json_string(const std::string &text);
  std::string
  json_array(const std::vector<std::string> &encoded_values);

  class JsonObject
  {
  public:
    // `encoded_value` is JSON text (from the functions above or str()).
    JsonObject &
    add(const std::string &key, std::string encoded_value);
    // Indented, one member per line.
    std::string
    str(int indent = 0) const;

  private:
    std::vector<std::pair<std::string, std::string>> members;
  };
} // namespace fsci::transfer::cli
