#pragma once
// A* path planning on an occupancy grid built from a FloorPlan. The grid holds, for every cell centre, the
// exact distance to the nearest wall or box, so blocking (clearance) and the keep-off-walls cost are lookups.
// Segments that the path keeps after shortcutting are checked exactly against the geometry, not sampled.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/common/pose2d.hpp"
#include "core/robot/floor_plan.hpp"

namespace smartobj::core::robot {

struct GridPlannerConfig {
  double resolution_m = 0.1;
  double clearance_m = 0.32;           // robot radius + margin: cells closer than this to an obstacle are blocked
  double preferred_clearance_m = 0.6;  // cells closer than this cost extra (paths keep off walls when they can)
  // Extra cost per metre travelled at clearance_m, falling linearly to 0 at preferred_clearance_m.
  double clearance_cost_weight = 2.0;
};

class GridPlanner {
 public:
  GridPlanner(const FloorPlan& plan, GridPlannerConfig config = {});

  // Inside the bounds and at least clearance_m away from every wall and box.
  bool free(common::Point2D p) const;
  // Inside the floor plan's bounds (walls and boxes aside).
  bool inside(common::Point2D p) const;
  // Nearest free point (cell centre) within max_radius_m of p, nearest first (ties: lower cell index), or nullopt.
  std::optional<common::Point2D> nearest_free(common::Point2D p, double max_radius_m = 1.5) const;
  // 8-connected A* with octile heuristic and a cost term for cells inside preferred_clearance_m; start and goal
  // snap to their nearest free cell when blocked (within 1.5 m and not behind a wall; a start failing that, to
  // the nearest within 4 m: a pose estimate that left the free space). Result: waypoints after `from`, simplified by
  // line-of-sight shortcutting over free space (few waypoints, corners only), the last one the (snapped) goal.
  // When `from` is blocked the first waypoint is its snapped cell. nullopt when no path exists.
  std::optional<std::vector<common::Point2D>> plan(common::Point2D from, common::Point2D to) const;
  // Length of the straight segments from `from` through `path`.
  static double path_length(common::Point2D from, const std::vector<common::Point2D>& path);
  // True when the straight segment a-b crosses no wall (thickness ignored; furniture ignored because objects
  // stand on it): used to decide whether the camera can see a point.
  bool walls_clear(common::Point2D a, common::Point2D b) const;
  // As walls_clear, but a transparent (glass) wall does not block: whether the camera at a sees b.
  bool sight_clear(common::Point2D a, common::Point2D b) const;

  // Distance from p to the nearest wall surface or box (negative inside one); large when there is none.
  double obstacle_distance(common::Point2D p) const;
  // True when every point of segment a-b is inside the bounds and at least clearance_m from every obstacle.
  bool segment_free(common::Point2D a, common::Point2D b) const;

  const GridPlannerConfig& config() const { return config_; }
  const FloorPlan& floor_plan() const { return plan_; }
  int cols() const { return nx_; }
  int rows() const { return ny_; }

 private:
  struct Aabb {
    double x0, y0, x1, y1;
    // Distance between the two boxes (0 when they overlap).
    double gap(const Aabb& o) const {
      const double gx = std::max({0.0, o.x0 - x1, x0 - o.x1}), gy = std::max({0.0, o.y0 - y1, y0 - o.y1});
      return std::sqrt(gx * gx + gy * gy);
    }
  };
  // A box with its rotation precomputed: every grid cell is tested against every box.
  struct BoxFrame {
    double cx, cy, c, s, hx, hy;
    explicit BoxFrame(const FloorPlan::Box& box);
    common::Point2D to_local(common::Point2D p) const;
    double distance(common::Point2D p) const;  // negative inside
    double segment_distance(common::Point2D a, common::Point2D b) const;
  };

  int index(int ix, int iy) const { return iy * nx_ + ix; }
  common::Point2D centre(int idx) const;
  // The cell holding p, or -1 outside the grid.
  int cell_of(common::Point2D p) const;
  // Cell to start from / end at for p: its own cell when free, else the nearest free one in view within 1.5 m,
  // else (a start only) the nearest within 4 m.
  std::optional<int> snap_cell(common::Point2D p, bool is_start) const;
  // Nearest free cell within max_radius_m (ties: lower index); with visible_only, only cells seen past walls.
  std::optional<int> nearest_free_cell(common::Point2D p, double max_radius_m, bool visible_only) const;
  // Smallest distance from any point of segment a-b to an obstacle (negative when it enters one); exact when
  // below cap, otherwise only known to be at least cap (far obstacles are skipped).
  double segment_clearance(common::Point2D a, common::Point2D b, double cap) const;
  // 0 at preferred_clearance_m and beyond, 1 at clearance_m.
  double penalty(double distance) const;
  std::optional<std::vector<int>> astar(int start, int goal) const;

  FloorPlan plan_;
  GridPlannerConfig config_;
  std::vector<BoxFrame> boxes_;
  std::vector<Aabb> wall_boxes_, box_boxes_;  // bounds of each wall (with thickness) and each box
  int nx_ = 0, ny_ = 0;
  std::vector<double> distance_;  // obstacle_distance at each cell centre
  std::vector<std::uint8_t> free_;
  std::vector<double> penalty_;  // clearance_cost_weight * penalty(distance_) at each cell
  std::vector<std::uint8_t> moves_;  // bit k: the move (kDx[k], kDy[k]) from this cell is open
};

// How much longer the path from `from` to `to` is with `after` than with `before` (e.g. once an obstacle is
// added): infinite when only `before` reaches `to`, 0 when neither does (nothing is lost).
double added_path_length(const GridPlanner& before, const GridPlanner& after, common::Point2D from,
                         common::Point2D to);

}  // namespace smartobj::core::robot
