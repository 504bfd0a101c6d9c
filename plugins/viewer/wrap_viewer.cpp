// The viewer module: viewer.show{}, viewer.render{}, viewer.snapshot{}, viewer.chart(),
// viewer.mannequin{}, viewer.export{}. Thin: reads options, calls the domain code, returns plain tables.
#include "chart.h"
#include "couple.h"
#include "gltf_export.h"
#include "scene.h"
#include "mannequin.h"
#include "render.h"
#include "window.h"
#include "audio.h"
#include "plugin_log.h"

#include "duet/files.h"
#include "duet/text.h"
#include "duet/lua_classes.h"
#include "duet/luax.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

namespace duet::viewer {

namespace {


// footplans = {leader_footplan, partner_footplan}: two duet.Footplan (one dancer each).
bool footplans_field(lua_State* L, const lua::Options& o, Footplan& out) {
    if (o.push("footplans") == LUA_TNIL) {
        lua_pop(L, 1);
        return false;
    }
    if (!lua_istable(L, -1) || lua_rawlen(L, -1) != 2) {
        lua_pop(L, 1);
        o.fail("footplans", "{leader, partner} of duet.Footplan");
    }
    DancerFootplan* parts[2] = {&out.leader, &out.partner};
    for (int i = 0; i < 2; ++i) {
        lua_rawgeti(L, -1, i + 1);
        auto fp = lua::test_object<DancerFootplan>(L, -1);
        lua_pop(L, 1);
        if (!fp) {
            lua_pop(L, 1);
            o.fail("footplans", "{leader, partner} of duet.Footplan");
        }
        *parts[i] = *fp;
    }
    lua_pop(L, 1);
    return true;
}

Couple couple_from(lua_State* L, const lua::Options& o) {
    Couple c;
    c.leader = o.object<Motion>("leader");
    c.partner = o.object<Motion>("partner");
    c.plan = o.object<DancePlan>("plan");
    c.song = o.object<Song>("song");
    Footplan fp;
    bool have = footplans_field(L, o, fp);
    c.finish(have ? &fp : nullptr);
    if (!c.leader && !c.partner && !c.plan)
        throw lua::ArgError(o.function_name() + ": nothing to show (give leader, partner and/or plan)");
    return c;
}

void size_field(lua_State* L, const lua::Options& o, int& w, int& h) {
    if (o.push("size") == LUA_TNIL) {
        lua_pop(L, 1);
        return;
    }
    bool ok = lua_istable(L, -1) && lua_rawlen(L, -1) == 2;
    long long v[2] = {0, 0};
    for (int i = 0; ok && i < 2; ++i) {
        lua_rawgeti(L, -1, i + 1);
        int isnum = 0;
        v[i] = lua_tointegerx(L, -1, &isnum);
        ok = isnum && v[i] >= 16 && v[i] <= 8192;
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    if (!ok) o.fail("size", "{width, height}, integers 16..8192");
    w = int(v[0]);
    h = int(v[1]);
}

CameraPreset camera_field(const lua::Options& o) {
    std::string c = o.choice("camera", "follow", {"front", "top", "follow"});
    return c == "front" ? CameraPreset::Front : c == "top" ? CameraPreset::Top : CameraPreset::Follow;
}

#define VIEWER_COUPLE_KEYS "leader", "partner", "plan", "song", "footplans"

int w_render(lua_State* L) {
    return lua::guard(L, [&] {
        lua::Options o(L, 1, "viewer.render",
                       {VIEWER_COUPLE_KEYS, "frames", "video", "size", "fps", "from", "to", "audio", "soundfont", "samples",
                        "camera", "hud", "footprints", "quiet", "context"});
        Couple c = couple_from(L, o);
        RenderOptions r;
        size_field(L, o, r.width, r.height);
        r.fps = o.number("fps", 30);
        r.from = o.number("from", 0);
        r.to = o.has("to") ? o.number("to", -1) : -1;
        r.frames = o.string("frames", "");
        r.video = o.string("video", "");
        r.audio = o.boolean("audio", true);
        r.soundfont = o.string("soundfont", "");
        r.samples = int(o.integer("samples", 0));  // speed first: the main job renders minutes of video
        r.camera = camera_field(o);
        r.hud = o.boolean("hud", true);
        r.scene.footprints = o.boolean("footprints", true);
        r.context = o.choice("context", "auto", {"auto", "egl", "glfw"});
        // Progress is for the terminal, not the log: it shows whatever DUET_LOG says ("quiet" hides it).
        if (!o.boolean("quiet", false)) r.progress = [](const std::string& s) { std::fprintf(stderr, "%s\n", s.c_str()); };
        RenderResult res = render(c, r);
        lua_createtable(L, 0, 6);
        lua::set_fields(L, {{"frames", res.frames}, {"seconds", res.seconds}, {"fps", res.render_fps},
                            {"audio", res.audio}, {"context", res.context}});
        if (!r.video.empty()) lua::set_field(L, "video", r.video);
        return 1;
    });
}

int w_snapshot(lua_State* L) {
    return lua::guard(L, [&] {
        lua::Options o(L, 1, "viewer.snapshot",
                       {VIEWER_COUPLE_KEYS, "time", "path", "size", "samples", "camera", "hud", "footprints", "context"});
        Couple c = couple_from(L, o);
        o.require("path");
        RenderOptions r;
        size_field(L, o, r.width, r.height);
        r.samples = int(o.integer("samples", 4));
        r.camera = camera_field(o);
        r.hud = o.boolean("hud", true);
        r.scene.footprints = o.boolean("footprints", true);
        r.context = o.choice("context", "auto", {"auto", "egl", "glfw"});
        std::string path = o.string("path", "");
        check_output_path(path);
        Image img = snapshot(c, o.number("time", 0), r);
        write_file_atomic(path, encode_png(img, 6));
        lua_pushstring(L, path.c_str());
        return 1;
    });
}

// viewer.chart(plan, path [, {leader_fp, partner_fp} | {footplans = {...}, columns = n, panel = px, song = s}])
//   -> number of footprints, {files written} (a long plan's PNG pages and overview: chart.h)
int w_chart(lua_State* L) {
    return lua::guard(L, [&] {
        auto plan = lua::check_object<DancePlan>(L, 1);
        std::string path = lua::check_string(L, 2);
        Couple c;
        c.plan = plan;
        ChartOptions co;
        Footplan fp;
        bool have = false;
        if (lua_istable(L, 3) && lua_rawlen(L, 3) == 2) {
            // The footplans themselves as the third argument.
            lua_newtable(L);
            lua_pushvalue(L, 3);
            lua_setfield(L, -2, "footplans");
            lua_replace(L, 3);
        }
        if (!lua_isnoneornil(L, 3)) {
            lua::Options o(L, 3, "viewer.chart", {"footplans", "columns", "panel", "song"});
            have = footplans_field(L, o, fp);
            if (auto song = o.object<Song>("song")) co.sections = song->sections;
            co.columns = int(o.integer("columns", co.columns));
            co.panel = int(o.integer("panel", co.panel));
            if (co.columns < 1 || co.columns > 50) o.fail("columns", "integer 1..50");
            if (co.panel < 120 || co.panel > 1000) o.fail("panel", "integer 120..1000 (pixels)");
        }
        c.finish(have ? &fp : nullptr);
        check_output_path(path);
        std::vector<std::string> files = write_chart(*plan, c.prints, path, co);
        lua_pushinteger(L, lua_Integer(c.prints.steps.size()));
        lua::push_strings(L, files);
        return 2;
    });
}

int w_mannequin(lua_State* L) {
    return lua::guard(L, [&] {
        lua::Options o(L, 1, "viewer.mannequin", {"x", "z", "yaw", "seconds", "fps", "period", "dancer"});
        std::string dancer = o.choice("dancer", "leader", {"leader", "partner"});
        bool partner = dancer == "partner";
        double seconds = o.number("seconds", 4), fps = o.number("fps", 60);
        if (!(seconds >= 0 && seconds <= 3600)) o.fail("seconds", "number 0..3600");
        if (!(fps > 0 && fps <= 240)) o.fail("fps", "number in (0, 240]");
        double x = o.number("x", partner ? duet::kPartnerDistance : 0.0);
        double yaw = o.number("yaw", partner ? M_PI : 0.0);
        auto m = std::make_shared<Motion>(mannequin_motion(x, o.number("z", 0), yaw, seconds, fps, o.number("period", 1.0)));
        m->source = "viewer.mannequin";
        lua::push_object(L, std::move(m));
        return 1;
    });
}

// viewer.export{path = "out/duet.glb", leader = m, partner = m} -> {path, bytes, skins, joints,
// frames, seconds, vertices, triangles}: the dancers as one glTF binary (gltf_export.h), each in
// the viewer's colour.
int w_export(lua_State* L) {
    return lua::guard(L, [&] {
        lua::Options o(L, 1, "viewer.export", {"path", "leader", "partner"});
        o.require("path");
        const std::string path = o.string("path", "");
        if (extension_of(path) != "glb") o.fail("path", "a path ending in .glb (glTF binary)");
        auto leader = o.object<Motion>("leader");
        auto partner = o.object<Motion>("partner");
        if (!leader && !partner) throw lua::ArgError("viewer.export: nothing to export (give leader and/or partner)");
        const Palette palette;
        std::vector<GltfDancer> dancers;
        if (leader) dancers.push_back({"leader", leader.get(), palette.leader});
        if (partner) dancers.push_back({"partner", partner.get(), palette.partner});
        const GltfSummary s = save_glb(path, dancers);
        lua::push_fields(L, {{"path", path}, {"bytes", (long long)s.bytes}, {"skins", s.skins}, {"joints", s.joints},
                             {"frames", s.frames}, {"seconds", s.seconds}, {"vertices", s.vertices},
                             {"triangles", s.triangles}});
        return 1;
    });
}

// The regenerate callback for the window: calls the Lua function with (seed, ik) and expects
// (leader, partner, plan [, {leader_footplan, partner_footplan}]) back; the footprints come from
// the footplans when given (as couple_from's do), else from the plan. Runs inside show(), i.e.
// inside l_show's guard.
struct Regenerate {
    lua_State* L;
    int ref;
    bool operator()(uint64_t seed, bool ik, Couple& out, std::string& error) const {
        lua_rawgeti(L, LUA_REGISTRYINDEX, ref);
        lua_pushinteger(L, lua_Integer(seed));
        lua_pushboolean(L, ik);
        if (lua_pcall(L, 2, 4, 0) != LUA_OK) {
            error = lua_tostring(L, -1) ? lua_tostring(L, -1) : "error in regenerate";
            lua_pop(L, 1);
            return false;
        }
        auto leader = lua::test_object<Motion>(L, -4);
        auto partner = lua::test_object<Motion>(L, -3);
        auto plan = lua::test_object<DancePlan>(L, -2);
        Footplan footplan;
        bool have_footplans = lua_istable(L, -1) && lua_rawlen(L, -1) == 2;
        DancerFootplan* parts[2] = {&footplan.leader, &footplan.partner};
        for (int i = 0; have_footplans && i < 2; ++i) {
            lua_rawgeti(L, -1, i + 1);
            auto fp = lua::test_object<DancerFootplan>(L, -1);
            lua_pop(L, 1);
            if (fp) *parts[i] = *fp;
            else have_footplans = false;
        }
        bool bad_footplans = !lua_isnil(L, -1) && !have_footplans;
        lua_pop(L, 4);
        if (!leader || !partner || bad_footplans) {
            error = "regenerate must return leader, partner (duet.Motion), optionally plan (duet.DancePlan) and "
                    "{leader, partner} of duet.Footplan";
            return false;
        }
        out.leader = leader;
        out.partner = partner;
        if (plan) out.plan = plan;
        out.finish(have_footplans ? &footplan : nullptr);
        return true;
    }
};

int w_show(lua_State* L) {
    int ref = LUA_NOREF;
    int n = lua::guard(L, [&] {
        lua::Options o(L, 1, "viewer.show",
                       {VIEWER_COUPLE_KEYS, "regenerate", "seed", "ik", "size", "samples", "music", "soundfont", "close_after",
                        "autoplay", "screenshot_dir", "screenshot_on_close"});
        Couple c = couple_from(L, o);
        ShowOptions s;
        size_field(L, o, s.width, s.height);
        s.samples = int(o.integer("samples", 4));
        s.seed = uint64_t(o.integer("seed", 1));
        s.ik = o.boolean("ik", true);
        s.music = o.boolean("music", true);
        s.soundfont = o.string("soundfont", "");
        s.close_after = o.number("close_after", -1);
        s.autoplay = o.boolean("autoplay", false);
        s.screenshot_dir = o.string("screenshot_dir", ".");
        s.screenshot_on_close = o.string("screenshot_on_close", "");
        int t = o.push("regenerate");
        if (t == LUA_TFUNCTION) {
            ref = luaL_ref(L, LUA_REGISTRYINDEX);
            s.regenerate = Regenerate{L, ref};
        } else {
            lua_pop(L, 1);
            if (t != LUA_TNIL) o.fail("regenerate", "function(seed, ik) returning leader, partner, plan");
        }
        s.log = [](const std::string& line) { plugin_log().info(line); };
        show(std::move(c), s);
        luaL_unref(L, LUA_REGISTRYINDEX, ref);
        ref = LUA_NOREF;
        return 0;
    });
    return n;
}

const luaL_Reg kFunctions[] = {
    {"show", w_show},
    {"render", w_render},
    {"snapshot", w_snapshot},
    {"chart", w_chart},
    {"mannequin", w_mannequin},
    {"export", w_export},
    {nullptr, nullptr},
};

} // namespace

int open_module(lua_State* L) {
    lua::new_module(L, kFunctions);
    lua::set_field(L, "id", "duet.viewer");
    lua::set_field(L, "soundfont", default_soundfont());
    return 1;
}

} // namespace duet::viewer
