/* Preloaded by `./run sanitize` only (LD_PRELOAD), never part of a demo.
 *
 * Mesa's EGL and OSMesa dlclose() the Gallium driver (and with it LLVM) when a
 * display is terminated. LeakSanitizer reports at exit, after that: the frames
 * of every allocation made inside the driver then belong to no module, so they
 * can be neither symbolised nor matched by a suppression, and Mesa's caches
 * would show up as leaks "in" whatever of our functions called into GL.
 * Keeping every library loaded until exit puts those frames back in their
 * modules, so tests/sanitize/lsan.supp can suppress exactly Mesa's and LLVM's
 * allocations by library name, and a leak in our code is still reported. */
int dlclose(void *handle) {
    (void)handle;
    return 0;
}
