// Particle states of a fracturing solid and the failure-event record.
#pragma once

#include <cstddef>
#include <cstdint>

#include "iksph/base/types.hpp"

namespace iksph {

/// State of a particle (`particle_set::state`). Intact particles have the
/// fracture mark xi = 1; damaged (dry crack) and water particles xi = 0
/// (paper Sect. 3.2, Eq. 12).
enum class particle_state : std::uint8_t {
  intact = 0,   ///< carries stress, xi = 1
  damaged = 1,  ///< dry crack face or natural fracture: no stress
  water = 2,    ///< pressurised fluid: loads its solid neighbours with -p_l n n^T
};

/// Which branch of a fracture criterion fired.
enum class failure_mode : std::uint8_t {
  none = 0,
  tensile = 1,  ///< tension cut-off (max principal stress)
  shear = 2,    ///< shear envelope (Mohr-Coulomb)
};

/// What an event records.
enum class event_kind : std::uint8_t {
  tensile_failure = 1,  ///< an intact particle failed in tension
  shear_failure = 2,    ///< an intact particle failed in shear
  wetted = 3,           ///< a damaged particle became water (discrimination, Sect. 4.2)
};

/// One entry of the failure-event log (SI units).
template <class Scalar, int Dim>
struct fracture_event {
  std::size_t step;                ///< step number at which it happened
  Scalar time;                     ///< s
  Scalar pressure;                 ///< water pressure p_l at that step, Pa
  index_type particle;             ///< particle index
  vector_t<Scalar, Dim> position;  ///< position, m
  event_kind kind;
};

}  // namespace iksph
