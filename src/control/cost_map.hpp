#pragma once
// Safety margin and planning cost of the TANGO BEV (docs/reference.md §11.3).
#include <opencv2/core/mat.hpp>

namespace tango::control {

// Erosion of a 0/1 CV_8UC1 grid with a k x k all-ones kernel anchored at (k/2, k/2), as
// kornia.morphology.erosion with its geodesic border (cells outside the grid never erode):
// E[r, c] = min F[r - k/2 .. r - k/2 + k - 1, c - k/2 .. c - k/2 + k - 1] over in-grid cells.
// For k = 2 the margin is one cell toward lower rows and columns. Returns sum(E).
int erodeGrid(const cv::Mat& free, int kernel_cells, cv::Mat& eroded);

// Planning cost from the eroded grid: B = k x k box mean with BORDER_REFLECT_101 (kornia
// box_blur 'reflect'), C = (1 - B) * cost_scale + 1, all in float32, and `cost` = C - min(C)
// (what the reference's graph uses; fully free neighbourhoods cost 0). B is the correctly
// rounded count / k^2 (the reference's conv2d summation order is not specified).
// cost: CV_32FC1, same size.
void costFromEroded(const cv::Mat& eroded, int blur_cells, double cost_scale, cv::Mat& cost);

}  // namespace tango::control
