#pragma once
// The box's periodic and mirror faces (boundaries/box_domain.hpp), as one boundary.
//
// confine: a real that crossed a periodic face is wrapped, one that crossed a mirror face is
// reflected back with its normal velocity reversed (a sign of too large a step: counted).
//
// add_ghosts: images of every entry within `width` of a face, the reals and the ghosts of the
// boundaries before it in the list (open faces' buffers, obstacles' wall particles and
// images): a periodic face gets shifted copies, a mirror face reflected copies with the
// normal velocity reversed (free-slip rigid wall, as in Monaghan's ghost-particle walls).
// Axes are processed in turn over the entries made so far, which produces the corner images.
//
// refresh_images: the images take the solved state of the entry they copy (the fields marked
// to_images in sph/particle_fields.hpp), so they enter the pair sums as exact images.
#include <cstdint>
#include <vector>

#include "boundaries/boundary.hpp"
#include "boundaries/box_domain.hpp"

namespace bsph {

template <int D>
class BoxGhosts final : public Boundary<D> {
 public:
  explicit BoxGhosts(const BoxDomain<D>& box) : box_(box) {}

  struct ConfineReport {
    std::size_t wrapped = 0;    // crossed a periodic face (normal)
    std::size_t reflected = 0;  // crossed a mirror wall (a sign of too large a step)
  };
  // Puts every real particle back into the box.
  ConfineReport confine_reals(Particles<D>& P) const;

  void confine(Particles<D>& P, const EvalContext&, EvalReport& rep) override { rep.reflected = confine_reals(P).reflected; }
  // Throws std::runtime_error when a mirrored axis is narrower than `width`.
  void add_ghosts(Particles<D>& P, GhostTable& ghosts, const GhostRequest& req, EvalReport&) override;
  void refresh_images(Particles<D>& P, GhostTable& ghosts) const override;
  void persist(StateArchive& ar) override {
    ar.section("box faces");
    ar(first_, flips_);
  }

 private:
  void add_image(Particles<D>& P, GhostTable& ghosts, std::size_t from, int axis, double xnew, bool flip,
                 std::int8_t face = -1);

  BoxDomain<D> box_;
  std::size_t first_ = 0;            // the entry of its first image, this evaluation
  std::vector<std::uint8_t> flips_;  // per ghost: the axes it is reflected along (bit d: axis d)
};

extern template class BoxGhosts<1>;
extern template class BoxGhosts<2>;

}  // namespace bsph
