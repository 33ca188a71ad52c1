// The optional members a policy may provide, declared once: every slot's concept names the ones
// it reads, and the stepper calls them only through the helpers below (no probing by name).
#pragma once

#include <concepts>
#include <cstddef>
#include <string_view>
#include <type_traits>
#include <vector>

namespace iksph {

/// A visitor of named run-time state, as `fields(v)` receives it: `v(name, field)` for each
/// field, in a fixed order. `field` is a scalar, a std::size_t or a std::vector of trivially
/// copyable values; `v(name, field, resizable)` marks a vector whose length may change during a
/// run (the checkpoint then stores its length). drive/checkpoint.hpp has the two visitors that
/// save and restore; `null_state_visitor` below is the one the concepts are checked with.
struct null_state_visitor {
  template <class T>
  void operator()(std::string_view, T&, bool = false) const noexcept {}
};

/// Optional `p.validate()`: throws std::invalid_argument naming the offending field and its
/// allowed range. The stepper's constructor calls it on every policy that has it.
template <class P>
concept HasValidate = requires(const P p) {
  p.validate();
};

/// Optional `p.active()` -> bool: a policy that can be switched off at run time says so; the
/// stepper then skips it where that is cheaper (e.g. it keeps the clean-row sweeps).
template <class P>
concept HasActive = requires(const P p) {
  { p.active() } -> std::convertible_to<bool>;
};

/// Optional `p.fields(v)` (and `fields(v) const`): a policy with run-time state (a time it
/// recorded, a per-particle array it owns) visits it field by field, so that a checkpoint saves
/// and restores it without knowing the policy. The const overload is called to save, the
/// non-const one to restore; both visit the same fields in the same order (write one member
/// template `template <class Self, class V> static void visit(Self& self, V& v)` and call it
/// from both when they would otherwise repeat each other).
template <class P>
concept HasState = requires(P p, const P cp, null_state_visitor v) {
  p.fields(v);
  cp.fields(v);
};

/// Calls `p.validate()` when P provides it.
template <class P>
void validate_policy(const P& p) {
  if constexpr (HasValidate<P>) p.validate();
}

/// `p.active()` when P provides it, else true.
template <class P>
[[nodiscard]] bool policy_active(const P& p) {
  if constexpr (HasActive<P>)
    return static_cast<bool>(p.active());
  else
    return true;
}

/// `p.fields(v)` when P has state, else nothing.
template <class P, class V>
void visit_policy_state(P& p, V& v) {
  if constexpr (HasState<std::remove_const_t<P>>) p.fields(v);
}

}  // namespace iksph
