// Direct-send compositing of the ranks' partial images: each rank composites one strip of rows, rank 0 gathers the strips.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include <mpi.h>

#include "core/util/image.h"

namespace vs {

// Collective over `comm`, whose ranks are the parts in `order` (front to back, every rank
// once): the rows of `rect` are cut into one strip per rank; every rank sends each strip of its
// `partial` image (over `rect` only) to the strip's rank, which composites what it receives
// front to back (composite_behind), and rank 0 gathers the composited strips into `composite`
// (rank 0 only: a partial image of the whole frame, kept between renders so that an overlay
// sends only its dirty rectangle). Every rank passes the same `rect` and `order`. Returns the
// bytes this rank sent to other ranks. `before_part`, when given, sees each part's turn in this
// rank's strip: the part, the strip composited so far (what lies in front of it) and where the
// strip lies in the frame.
using StripObserver = std::function<void(int part, const Image& front, const Rect& strip)>;
std::size_t direct_send(const Image& partial, const Rect& rect, const std::vector<int>& order, MPI_Comm comm,
                        Image* composite, const StripObserver& before_part = {});

// The rows [y0, y1) of `rect` that rank `r` of `ranks` composites.
Rect composite_strip(const Rect& rect, int r, int ranks);

}  // namespace vs
