// A fixture, never compiled: maps/ must not include anything above it.
#include "planning/world.h"
