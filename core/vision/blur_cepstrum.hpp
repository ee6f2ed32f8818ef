#pragma once
// Reading a blur from the cepstrum of an image's mean power spectrum (design in MOBIF.md, step 2).
// A box PSF of length L along d multiplies the spectrum by sinc^2(pi L u.d): zero lines across d every
// 1/L, whose logarithm has a Fourier series of negative terms, so the cepstrum (the Fourier transform of
// the log power spectrum) has a negative peak at +-L d (and weaker ones at 2L, 3L). A disc of radius R
// puts near-periodic zero rings every ~1/(2R) in the spectrum: a negative ring at quefrency 2R. A
// periodic texture, by contrast, puts *positive* peaks at its period, so the sign tells them apart.
#include <vector>

#include <opencv2/core.hpp>

namespace smartobj::core::vision {

struct CepstrumConfig {
  int window_px = 64;       // square DFT window at analysis resolution (Hann-tapered)
  int stride_px = 32;       // step between windows (analysis px)
  double min_texture = 4.0; // mean squared gradient (grey levels^2) for a window to count
  int angles = 48;          // directions sampled over [0, pi): 3.75 deg
  int min_radius = 3;       // shorter quefrencies carry the spectrum's envelope, not its zeros
  int max_radius = 28;      // longest quefrency read (analysis px, < window_px / 2)
};

// Mean power spectrum of the textured windows (Welch), CV_32F window_px x window_px, unshifted. Not
// normalised per window: a faint window's spectrum is mostly sensor noise, which would fill the zeros.
// Empty if no window is textured. `windows` receives the number used.
cv::Mat mean_power_spectrum(const cv::Mat& img32, const CepstrumConfig& c, int& windows);

// The real cepstrum of a power spectrum (same layout), in polar samples: rows = radius 0..max_radius,
// columns = angles over [0, pi).
cv::Mat polar_cepstrum(const cv::Mat& power, const CepstrumConfig& c);

struct CepstrumReading {
  // Strongest single-direction negative peak: radius (analysis px, sub-pixel), angle (rad, [0, pi)),
  // score = depth below the median over directions at that radius in robust standard deviations,
  // plus half the score of its second harmonic at twice the radius.
  double line_radius = 0, line_angle = 0, line_score = 0;
  // Deepest ring of the median-over-directions profile (local minimum): radius and score in standard
  // deviations of that profile's tail.
  double ring_radius = 0, ring_score = 0;
};

// `line_axes` (one flag per sampled angle, empty = all) restricts the line search to the axes a motion
// blur could have: along a blur's axis the image has lost its gradient energy, so a cepstral line on an
// axis that still has it is the texture's own (staggered bricks), not a blur.
CepstrumReading read_cepstrum(const cv::Mat& polar, const CepstrumConfig& c, const std::vector<bool>& line_axes = {});

}  // namespace smartobj::core::vision
