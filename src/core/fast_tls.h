#pragma once
// thread_local variables on hot paths. In position-independent code (the libraries are
// built so for the Python module) a thread_local is reached by a call into the dynamic
// linker at every use unless it is declared to live in the initial thread-local block;
// the few pointers and vectors marked so fit the room glibc keeps for modules loaded later.
#define STOKESLUX_FAST_TLS [[gnu::tls_model("initial-exec")]]
