#pragma once
#define KANEGEN_VERSION "0.1.0"
