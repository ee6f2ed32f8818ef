#pragma once
// How a run directory's pictures are encoded, so a batch of runs stays small (bench/batch/README.md):
//  - drawings (map.png, maps/) as PNG at zlib level 6 with zlib's default filtering: OpenCV's own default
//    for PNG (level 1, run-length coding) is 2x larger on these plots; level 6 costs about 20 ms more a picture;
//  - camera frames with overlays (recognitions/) as JPEG at quality 85: a rendered frame's sensor noise does
//    not compress losslessly (about 390 KB as PNG, 40 KB as this JPEG, and faster to write).
#include <cstdint>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace smartobj::sim::output {

std::vector<std::uint8_t> encode_drawing_png(const cv::Mat& bgr);
std::vector<std::uint8_t> encode_frame_jpeg(const cv::Mat& bgr);

}  // namespace smartobj::sim::output
