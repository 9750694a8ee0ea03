// ibrrt — the whole public API.
#pragma once

#include "ibrrt/b_rrt_star.hpp"
#include "ibrrt/birrt.hpp"
#include "ibrrt/config.hpp"
#include "ibrrt/ib_rrt_star.hpp"
#include "ibrrt/occupancy_grid.hpp"
#include "ibrrt/params.hpp"
#include "ibrrt/planner.hpp"
#include "ibrrt/rrt_star.hpp"
#include "ibrrt/static_planner.hpp"
#include "ibrrt/status.hpp"
#include "ibrrt/world.hpp"
