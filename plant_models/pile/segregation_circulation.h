#pragma once

// The pile's surface-flow circulation (segregation.h, "surface_flow"): the volume fluxes
// through the faces of the pile's grid that carry the flowing layer towards the front and
// return it below. Only segregation.cc uses it.

#include <vector>

#include "plant_models/pile/segregation_ode.h"

namespace sampleline::plant::segregation_detail {

// The surface-flow circulation as a discrete stream function psi at cell corners, so
// the volume flux field is divergence-free cell by cell (each cell keeps its volume).
// psi(I, K) = volume flux towards the back through x face I below layer boundary K.
// In the flowing layer (the top `flowing_layer_fraction` of each column's volume) the
// velocity towards the front falls linearly from the surface speed u_s (at the top) to
// zero at the layer's base, as in heap flow (u_s = shear rate * flowing depth when the
// speed ratio is 1); the return flow below is uniform and closes each face's balance.
// Along x the speed is scaled by sin(pi x / L): the flow turns down at the front (the
// toe of the front slope) and up at the back (under the pour).
//
// Fills s.x_face_volume_flux and s.z_face_volume_flux from s.x_face_area_m2 and the
// columns' layer boundary heights `layer_z_m` (nz + 1 per column, nx columns); the layers
// from `first_flowing` up flow, at `shear_speed_1_per_s` times the flowing depth.
void BuildCirculation(PileOdeSystem& s, const std::vector<double>& layer_z_m, int nx, int nz,
                      int first_flowing, double shear_speed_1_per_s);

}  // namespace sampleline::plant::segregation_detail
