#pragma once
// covis::InputError and covis::DeviceError, defined with the device layer (drivers/device/errors.h) so that the
// drivers and the twin throw the same types without including the vision library.

#include "drivers/device/errors.h"
