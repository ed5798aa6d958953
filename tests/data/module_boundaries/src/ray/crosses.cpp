// A fixture for design.ModuleBoundariesCatchACrossing: ray may not include raster (DESIGN.md).
#include "shadelab/raster/bin.hpp"
#include "shadelab/shading/lighting.hpp"
