// The viewer's script (viewer/src bundled with three.js by esbuild at build time) as bytes of
// the library, through the assembler's .incbin; an empty stand-in when the build had no npm.
#ifdef JETRIDGE_VIEWER_JS
__asm__(".section .rodata\n"
        ".global jetridge_viewer_js\n"
        ".global jetridge_viewer_js_end\n"
        ".balign 16\n"
        "jetridge_viewer_js:\n"
        ".incbin \"" JETRIDGE_VIEWER_JS "\"\n"
        "jetridge_viewer_js_end:\n"
        ".byte 0\n"
        ".previous\n");
#else
extern "C" {
extern const char jetridge_viewer_js[] = "";
extern const char jetridge_viewer_js_end[] = "";
}
#endif
