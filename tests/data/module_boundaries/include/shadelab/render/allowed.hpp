// A fixture: render may include shading (render uses raster, raster uses shading).
#include "shadelab/shading/lighting.hpp"
