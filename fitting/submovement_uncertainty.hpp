// Standard errors of fitted submovements: the Fisher information of the sum-of-minimum-jerk
// position model under white Gaussian noise, inverted around each submovement.
#pragma once

#include <vector>

#include "fitting/preprocess.hpp"
#include "fitting/submovement.hpp"

namespace chaserig::fitting {

// The positions x(t) = c + sum_k a_k P((t - o_k) / d_k) with white noise of sigma per axis have
// Fisher information J'J / sigma^2 in the onsets o, durations d, displacements a and offset c.
// For each submovement it is built over its span +- pad_s from the submovements overlapping that
// span (the rest are settled or not begun there: the offset absorbs them) and inverted; the
// amplitude's error is that of |a| (the gradient a / |a|). sigma_m: the noise per axis; when
// `from_residual`, the residual RMS of the positions over the span is used where it is larger
// (a real hand is not exactly minimum-jerk, and that misfit is error too). Submovements whose
// information is singular (a pulse with no samples) get infinite errors.
std::vector<StandardErrors> standard_errors(const Segment& segment,
                                            const std::vector<Submovement>& submovements,
                                            double sigma_m, bool from_residual = true,
                                            double pad_s = 0.25);

// The Cramér-Rao bound of the same model: the errors an unbiased fit of the true submovements
// `truth` to positions on `segment`'s grid with noise sigma_m cannot beat (the residual is not
// used). Submovements are those of one segment, by onset.
inline std::vector<StandardErrors> cramer_rao_bound(const Segment& segment,
                                                    const std::vector<Submovement>& truth,
                                                    double sigma_m) {
  return standard_errors(segment, truth, sigma_m, false);
}

}  // namespace chaserig::fitting
