// Standard anatomical views (A, P, L, R, S, I) and the slicer's axial, coronal and sagittal
// planes in LPS world space, fitted to the data's world box; the default view on open; and
// the anatomical names of world directions (marker and slicer edge labels).
#pragma once

#include <optional>
#include <string>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "core/view/camera.h"
#include "core/view/slice.h"

namespace vs {

// Named for where the viewer stands: `anterior` looks from the front toward posterior.
enum class StandardView { anterior, posterior, left, right, superior, inferior };
inline constexpr StandardView kStandardViews[] = {StandardView::anterior, StandardView::posterior,
                                                  StandardView::left,     StandardView::right,
                                                  StandardView::superior, StandardView::inferior};

// "A", "P", "L", "R", "S", "I": the button label and the key.
const char* standard_view_letter(StandardView v);
const char* standard_view_name(StandardView v);  // "anterior", ...

// The camera of a standard view in LPS world (x patient left, y posterior, z superior): A, P, L
// and R with superior up, S and I with anterior up (as 3D Slicer's view buttons do). Target at
// the box centre; orthographic height (or perspective distance) fitted so the box fills an image
// of aspect width/height; projection and field of view kept from `current`.
CameraSettings standard_view(StandardView v, const Box& world_box, double aspect,
                             const CameraSettings& current = {});

// The view a volume opens with: anterior with superior up when its file states a patient
// orientation, otherwise the same camera on the grid's axes (+z up, seen from -y).
CameraSettings default_view(const Volume& volume, double aspect, const CameraSettings& current = {});

// The slicer's planes through the box centre, framing the box. Radiological convention, as 3D
// Slicer: axial seen from the feet (patient left on screen right, anterior up), coronal seen
// from the front (left on the right, superior up), sagittal seen from the patient's left
// (anterior on the left, superior up).
enum class SliceOrientation { axial, coronal, sagittal };
SlicePlane standard_slice_plane(SliceOrientation o, const Box& world_box);
const char* slice_orientation_name(SliceOrientation o);

// The anatomical letter of the LPS world axis nearest to `dir`: "L" for +x, "R" for -x, "P"/"A"
// for +y/-y, "S"/"I" for +z/-z. Without anatomy, "+x", "-x", ... . Nearest by the largest
// component, ties to the earlier axis.
std::string direction_label(glm::dvec3 dir, bool anatomical);

}  // namespace vs
