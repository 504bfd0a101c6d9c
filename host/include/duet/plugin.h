/* duet/plugin.h: the C ABI between the duet host and its plug-ins.
 *
 * A plug-in is a shared library that exports exactly one data symbol, `duet_plugin_entry`,
 * a `duet_plugin`. The host reads it before calling anything and checks, in order:
 *   abi_major == DUET_ABI_MAJOR, abi_minor <= the host's DUET_ABI_MINOR, struct_size.
 * Only then does it call init(). Everything a plug-in needs from the host comes through the
 * `duet_host` it is handed: services looked up by id with a revision ("duet.log/1").
 *
 * Minimal plug-in (C++):
 *
 *     #include <duet/plugin.h>
 *     static int open_hello(lua_State* L) { ...push the module table...; return 1; }
 *     DUET_PLUGIN(
 *         "example.hello", "1.0.0", "Says hello", "hello", NULL,
 *         NULL, NULL, open_hello)
 */
#ifndef DUET_PLUGIN_H
#define DUET_PLUGIN_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define DUET_ABI_MAJOR 1
#define DUET_ABI_MINOR 0

struct lua_State;

/* Log levels for the duet.log/1 service. */
enum duet_log_level { DUET_LOG_DEBUG = 0, DUET_LOG_INFO = 1, DUET_LOG_WARN = 2, DUET_LOG_ERROR = 3 };

/* What the host offers a plug-in. Valid from init() until deinit() returns. */
typedef struct duet_host {
    uint32_t abi_major;
    uint32_t abi_minor;
    uint32_t struct_size; /* sizeof(duet_host) of the host that filled it */
    /* A service by id with revision, such as "duet.log/1"; NULL when nobody provides it.
     * Asking for a service that a plug-in declares (duet_plugin.services) loads that plug-in. */
    const void* (*get_service)(const struct duet_host* host, const char* id);
    /* Publishes a service for other plug-ins; 0 on success, -1 when the id is taken. */
    int (*add_service)(const struct duet_host* host, const char* id, const void* service);
    void* host_data; /* the host's own; plug-ins leave it alone */
} duet_host;

/* Service "duet.log/1": messages to the host's log (standard error by default). */
typedef struct duet_log_v1 {
    void (*log)(int level, const char* source, const char* message);
} duet_log_v1;

/* Service "duet.lua/1": the Lua state the host runs scripts in. */
typedef struct duet_lua_v1 {
    struct lua_State* (*state)(void);
} duet_lua_v1;

/* The entry a plug-in exports as `duet_plugin_entry`. */
typedef struct duet_plugin {
    uint32_t abi_major;       /* DUET_ABI_MAJOR the plug-in was built with */
    uint32_t abi_minor;       /* DUET_ABI_MINOR the plug-in was built with */
    uint32_t struct_size;     /* sizeof(duet_plugin) the plug-in was built with */
    const char* id;           /* reverse-dotted, unique: "duet.midi" */
    const char* version;      /* the plug-in's own version: "1.2.0" */
    const char* description;  /* one line */
    const char* lua_module;   /* the name `require` loads it by ("midi"), or NULL */
    const char* const* services; /* NULL-terminated ids it publishes in init, or NULL */
    /* 0 on success; otherwise non-zero with a message in error[0..error_size). */
    int (*init)(const duet_host* host, char* error, size_t error_size);
    void (*deinit)(void);
    /* Pushes the Lua module (a table) and returns 1, like a luaopen_ function. NULL if none. */
    int (*open_lua)(struct lua_State* L);
} duet_plugin;

#ifdef __cplusplus
#define DUET_EXTERN_C extern "C"
#else
#define DUET_EXTERN_C
#endif

/* Defines the entry symbol with this header's ABI numbers. */
#define DUET_PLUGIN(id, version, description, lua_module, services, init, deinit, open_lua) \
    DUET_EXTERN_C __attribute__((visibility("default"))) const duet_plugin duet_plugin_entry = { \
        DUET_ABI_MAJOR, DUET_ABI_MINOR, (uint32_t)sizeof(duet_plugin), id, version, description, \
        lua_module, services, init, deinit, open_lua }

#ifdef __cplusplus
}
#endif

#endif /* DUET_PLUGIN_H */
