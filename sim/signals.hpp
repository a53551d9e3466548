#pragma once
// SIGINT/SIGTERM only raise a flag; the time loop checkpoints and exits.
namespace granvdw::signals {

void install();
int pending();  // the signal number received, or 0

}  // namespace granvdw::signals
