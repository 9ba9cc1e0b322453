// LD_PRELOAD shim for the asan test preset only: dlclose() does nothing, so the Vulkan driver (libvulkan_lvp),
// the validation layer and LLVM stay mapped until exit. Without it the Vulkan loader unloads them at
// vkDestroyInstance and LeakSanitizer's report at exit shows their allocations as "<unknown module>", which no
// suppression can match and no one can read. It hides nothing: every leak is still reported, now with its module.
// Built without sanitizers (it is preloaded into ctest, bash and python too, where it is harmless).
extern "C" int dlclose(void*) { return 0; }
