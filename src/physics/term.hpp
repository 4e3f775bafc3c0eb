#pragma once
// The contract of a pair term, checked where terms are assembled (sim/pair_forces.hpp). A
// term is a small struct the force loop (sph/pair_loop.hpp) calls for every interacting pair
// (i, j) of a real particle i; it reads what sph/pair_data.hpp gives it and adds into i's
// sums only, so the loop needs no locks.
//
//   PairTerm            void pair(const SelfData&, const PairData&, const FieldView&, Accum&) const
//   PairTermWithLocal   a `Local` (default-constructible, one per i, for sums that are not a
//                       or du/dt: a gradient estimate), with
//                         void pair(const SelfData&, const PairData&, const FieldView&, Accum&, Local&) const
//                         void finish(const SelfData&, const Local&) const   (once per i, after its sums)
//   MassExchangingTerm  a PairTerm with `static constexpr bool exchanges_mass = true` (the loop then
//                       stores dm/dt), which also says what a trade brings along:
//                         void receive(const SelfData&, double phi, const Vec& v, double u, Accum&) const
//                       (phi of mass into i from a partner of velocity v and internal energy u;
//                       the obstacle images' return uses it, physics/image_trades.hpp), and
//                         bool may_trade(double m_i, double m_j, double vdx) const
//                       (false where pair() would trade nothing, from the masses and v_ij . x_ij
//                       alone: the return skips those pairs before their kernel sums)
// and, for any term, optional hooks around the loop, called once per evaluation:
//   void prepare(const EvalContext&, Particles&)    before the loop
//   void complete(const EvalContext&, Particles&)   after it (the switches update alpha, kappa)
// Terms whose coefficient is per particle (ParticleAlpha, ParticleKappa) need the switch
// that evolves it; the assembly adds it (sim/pair_forces.hpp).
#include <concepts>

#include "sph/eval_context.hpp"
#include "sph/pair_data.hpp"
#include "sph/particles.hpp"

namespace bsph {

template <class T, int D>
concept PairTerm = std::copy_constructible<T> &&
                   requires(const T& t, const SelfData<D>& s, const PairData<D>& p, const FieldView<D>& f, Accum<D>& a) {
                     { t.pair(s, p, f, a) } -> std::same_as<void>;
                   };

template <class T, int D>
concept PairTermWithLocal =
    std::copy_constructible<T> && std::default_initializable<typename T::Local> &&
    requires(const T& t, const SelfData<D>& s, const PairData<D>& p, const FieldView<D>& f, Accum<D>& a,
             typename T::Local& l) {
      { t.pair(s, p, f, a, l) } -> std::same_as<void>;
      { t.finish(s, l) } -> std::same_as<void>;
    };

template <class T, int D>
concept MassExchangingTerm = PairTerm<T, D> && exchanges_mass<T>() &&
                             requires(const T& t, const SelfData<D>& s, double phi, const Vec<D>& v, double u,
                                      Accum<D>& a) {
                               { t.receive(s, phi, v, u, a) } -> std::same_as<void>;
                               { t.may_trade(phi, phi, phi) } -> std::same_as<bool>;
                             };

// Any term the loop accepts; a term that says it exchanges mass must say what a trade brings.
template <class T, int D>
concept Term = (PairTerm<T, D> || PairTermWithLocal<T, D>) && (!exchanges_mass<T>() || MassExchangingTerm<T, D>);

// The optional hooks, called when a term has them.
template <class T, int D>
void prepare(T& t, const EvalContext& ctx, Particles<D>& P) {
  if constexpr (requires { t.prepare(ctx, P); }) t.prepare(ctx, P);
}
template <class T, int D>
void complete(T& t, const EvalContext& ctx, Particles<D>& P) {
  if constexpr (requires { t.complete(ctx, P); }) t.complete(ctx, P);
}

}  // namespace bsph
