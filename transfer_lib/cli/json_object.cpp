#include "transfer_lib/cli/json_object.hpp"

#include <cmath>
#include <cstdio>

namespace fsci::transfer::cli
{
  std::string
  json_number(double value)
  {
    if (!std::isfinite(value))
      return "null";
    // 17 significant digits: the double round-trips.
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", value);
    return buffer;
  }

  std::string
  json_integer(std::int64_t value)
  {
    return std::to_string(value);
  }

  std::string
  json_string(const std::string &text)
  {
    std::string encoded = "\"";
    for (const char c : text)
      switch (c)
        {
          case '"':
            encoded += "\\\"";
            break;
          case '\\':
            encoded += "\\\\";
            break;
          case '\n':
            encoded += "\\n";
            break;
          case '\t':
            encoded += "\\t";
            break;
          default:
            if (static_cast<unsigned char>(c) < 0x20)
              {
                char escape[8];
                std::snprintf(escape, sizeof escape, "\\u%04x", c);
                encoded += escape;
              }
            else
              encoded += c;
        }
    return encoded + "\"";
  }

  std::string
  json_array(const std::vector<std::string> &encoded_values)
  {
    std::string encoded = "[";
    for (std::size_t i = 0; i < encoded_values.size(); ++i)
      encoded += (i == 0 ? "" : ", ") + encoded_values[i];
    return encoded + "]";
  }

  JsonObject &
  JsonObject::add(const std::string &key, std::string encoded_value)
  {
    members.emplace_back(key, std::move(encoded_value));
    return *this;
  }

  std::string
  JsonObject::str(int indent) const
  {
    const std::string inner(indent + 2, ' ');
    std::string       text = "{\n";
    for (std::size_t i = 0; i < members.size(); ++i)
      text += inner + json_string(members[i].first) + ": " + members[i].second +
              (i + 1 < members.size() ? ",\n" : "\n");
    return text + std::string(indent, ' ') + "}";
  }
} // namespace fsci::transfer::cli
