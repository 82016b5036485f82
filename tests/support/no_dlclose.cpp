// Preloaded into the viz and app tests of the sanitizer build only.
// LeakSanitizer reports at exit, after Qt and the GL driver have unloaded
// their plugins: blocks still referenced from an unloaded library's data
// look leaked, with stacks into "<unknown module>" that no suppression can
// name. Keeping every library loaded removes those false reports and keeps
// real ones attributable.
extern "C" int dlclose(void*) { return 0; }
