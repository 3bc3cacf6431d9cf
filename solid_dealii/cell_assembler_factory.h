#ifndef FSCI_SOLID_CELL_ASSEMBLER_FACTORY_H
#define FSCI_SOLID_CELL_ASSEMBLER_FACTORY_H

#include "solid_dealii/finite_strain_cell_assembler.h"
#include "solid_dealii/solid_model.h"

#include <memory>

namespace fsci::solid
{
  /**
   * The cell assembler of a body's Materials/<body>/Material law, for the
   * Newton solver: St. Venant–Kirchhoff and compressible neo-Hookean point
   * by point, the nearly incompressible neo-Hookean law with its projected
   * dilatation, and "linear elastic" as the geometrically linear law (for a
   * linear body in a run that has finite-strain bodies too).
   */
  template <int dim>
  std::unique_ptr<FiniteStrainCellAssembler<dim>>
  make_finite_strain_cell_assembler(const Body<dim> &body);
} // namespace fsci::solid

#endif
