#ifndef FSCI_SOLID_INPUT_ERROR_H
#define FSCI_SOLID_INPUT_ERROR_H

#include <stdexcept>
#include <string>

namespace fsci::solid
{
  /**
   * Bad input: a parameter file, a mesh, a physical name or a value that the
   * solid cannot run with. The message names the file, entry or tag, so the
   * user can fix the input without reading the source.
   */
  class InputError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };
} // namespace fsci::solid

#endif
