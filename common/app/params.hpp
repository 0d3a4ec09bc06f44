// Parameters, declared once. One declaration gives the ImGui widget, the
// `--set name=value` flag, the `--list-params` line, range checking, preset
// values and the screenshot metadata. Presets are named sets of values: the
// lecture's steps, PageUp/PageDown, the golden screenshots and the docs images.
#pragma once

#include <functional>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ms {

enum class ParamType { Float, Int, Bool, Enum, Color, Vec3, Vec4 };

class Param {
public:
    // Fluent metadata, e.g. params.addFloat("f", &f, 1, 0.1f, 10).unit("u").help("focal distance").
    Param& label(std::string s) { label_ = std::move(s); return *this; }
    Param& unit(std::string s) { unit_ = std::move(s); return *this; }
    Param& help(std::string s) { help_ = std::move(s); return *this; }
    Param& group(std::string s) { group_ = std::move(s); return *this; }
    Param& format(std::string s) { format_ = std::move(s); return *this; }
    // Shown in the panel but not drawn as a widget (set by the demo or the camera).
    Param& hidden() { hidden_ = true; return *this; }
    // The widget is shown only while *flag is true (e.g. B's coordinates while show_B is on).
    Param& visibleWhen(const bool* flag) { visibleWhen_ = flag; return *this; }
    // Called after the value is set by someone: the widget, --set, a preset's value. Not by a
    // reset to the default, nor when the demo writes the variable itself. Replaces comparing
    // a frame with the last one to find what the user edited.
    Param& onChange(std::function<void()> f) { onChange_ = std::move(f); return *this; }
    // While f() is true the demo rewrites this value itself from other parameters (rotations: a
    // representation that is not the one being edited follows the edited one): it is then no part
    // of the state, and what reopens a state (a link, Params::changedSincePreset, a saved preset)
    // leaves it out, since --set would make it the edited one.
    Param& follows(std::function<bool()> f) { follows_ = std::move(f); return *this; }
    bool following() const { return follows_ && follows_(); }
    // An angle that measures an amount of turning (a path's total turn), not an
    // orientation: a preset step interpolates it straight, never the short way round.
    Param& turn() { turn_ = true; return *this; }
    // The names of a vector's components, in their order, for --list-params and the range in an
    // error ("w,x,y,z" for a quaternion stored as the slide writes Q = w + x·i + y·j + z·k); by
    // default "x,y,z" / "x,y,z,w" (a colour: "r,g,b").
    Param& components(std::string names) { components_ = std::move(names); return *this; }

    const std::string& name() const { return name_; }
    const std::string& displayLabel() const { return label_.empty() ? name_ : label_; }
    const std::string& unitText() const { return unit_; }
    const std::string& helpText() const { return help_; }
    const std::string& groupName() const { return group_; }
    ParamType type() const { return type_; }
    bool isHidden() const { return hidden_ || (visibleWhen_ && !*visibleWhen_); }
    // Angles carry the unit "°" (the convention: degrees in names and units).
    bool isAngle() const { return unit_ == "°"; }
    // An orientation angle whose range holds a whole turn: 350° and -10° are then the
    // same direction, and a preset step goes the short way round (app/transitions).
    bool isPeriodicAngle() const { return isAngle() && !turn_ && max_ - min_ >= 360.0f; }
    float minValue() const { return min_; }
    float maxValue() const { return max_; }
    // An enum's choices, in their order (their names as --set takes them).
    const std::vector<std::string>& choices() const { return choices_; }
    // The widget's printf format ("%.3f" unless the demo chose one), for the web page's step.
    const std::string& formatText() const { return format_; }
    // The value as numbers, component-wise (ints, bools, enums in x); for transitions.
    int componentCount() const;
    glm::vec4 components() const;
    // Sets the numbers, each clamped to the range (ints rounded, bools x != 0).
    void setComponents(const glm::vec4& v);

    // Parses and range-checks; throws UsageError naming the parameter, the value and what is allowed.
    void setFromString(const std::string& text);
    // The same without onChange: restoring a recorded state (--from), where every value comes
    // back at once and none of them is an edit.
    void restoreFromString(const std::string& text) { assign(text); }
    std::string valueString() const;
    std::string defaultString() const;
    std::string rangeString() const;  // "[0.1, 10]", "one of a|b|c", "true|false", ...
    void reset();
    // Draws the ImGui widget; true when the user changed the value this frame.
    bool drawWidget();
    // True while the widget is being dragged this frame (for highlighting).
    bool isActive() const { return active_; }
    // 0..1: how strongly the widget is tinted as "just changed by a preset step"
    // (app/transitions sets it, fading; drawWidget draws it, wherever the widget is drawn).
    void setHighlight(float h) { highlight_ = h; }
    float highlight() const { return highlight_; }

private:
    friend class Params;
    void assign(const std::string& text);
    void notify() const {
        if (onChange_) onChange_();
    }
    void written() const {
        if (writes_) ++*writes_;
    }
    std::function<void()> onChange_;
    std::function<bool()> follows_;
    unsigned long* writes_ = nullptr;  // the owning Params' count of writes
    std::string name_, label_, unit_, help_, group_, format_, components_;
    ParamType type_ = ParamType::Float;
    bool hidden_ = false, active_ = false, turn_ = false;
    void* target_ = nullptr;
    const bool* visibleWhen_ = nullptr;
    glm::vec4 def_{0.0f};  // default, component-wise (ints, bools, enums in x)
    float min_ = 0.0f, max_ = 1.0f;
    float highlight_ = 0.0f;
    std::vector<std::string> choices_;
};

// A preset's values, (parameter, value) in the --set syntax, applied in order over the defaults.
using PresetValues = std::vector<std::pair<std::string, std::string>>;

// A preset is data: its name, its title and its values.
struct Preset {
    std::string name;     // used by --preset NAME and golden file names
    std::string title;    // one line for the panel and --list-presets
    PresetValues values;  // applied over the defaults
    std::string caption;  // one or two sentences: what the class should notice (lecture mode, --list-presets)
};

class Params {
public:
    Param& addFloat(const std::string& name, float* v, float def, float min, float max);
    Param& addInt(const std::string& name, int* v, int def, int min, int max);
    Param& addBool(const std::string& name, bool* v, bool def);
    Param& addEnum(const std::string& name, int* v, std::vector<std::string> choices, int def);
    Param& addColor(const std::string& name, glm::vec3* v, const glm::vec3& def);
    Param& addVec3(const std::string& name, glm::vec3* v, const glm::vec3& def, float min, float max);
    Param& addVec4(const std::string& name, glm::vec4* v, const glm::vec4& def, float min, float max);

    // Throws UsageError for an unknown name (suggesting the closest one).
    Param& get(const std::string& name);
    const Param* find(const std::string& name) const;
    void set(const std::string& name, const std::string& value) { get(name).setFromString(value); }
    // "name=value" as given to --set.
    void setAssignment(const std::string& assignment);
    // Every --set of a run, in order. A parameter given twice is a UsageError:
    // otherwise the last would silently win over the first.
    void setAssignments(const std::vector<std::string>& assignments);
    // Writes these values in order as one change, all or none: an unknown name or a bad value
    // throws UsageError (as --set does) and leaves every parameter as it was.
    void setAll(const PresetValues& values);
    void resetAll();
    const std::vector<std::unique_ptr<Param>>& all() const { return params_; }
    // Closest declared name by edit distance, or "" when nothing is close.
    std::string closest(const std::string& name) const;

    // Presets
    void addPreset(std::string name, std::string title, PresetValues values);
    // ...with what the class should notice there (msgid, translated when shown).
    void addPreset(std::string name, std::string title, PresetValues values, std::string caption);
    const std::vector<Preset>& presets() const { return presets_; }
    // Resets to defaults and applies the preset's values. Throws UsageError for an unknown preset.
    void applyPreset(const std::string& name);
    // -1 when unknown; an old snake_case name (interpolate_all) finds its kebab-case preset.
    int presetIndex(const std::string& name) const;

    // What reopens the current state over the preset applied last (or the defaults), applied in
    // this order as --set NAME=TEXT: every parameter not following() whose value differs from
    // what that preset left, as valueString() writes it (read back exactly). A link holds these.
    PresetValues changedSincePreset() const;

    // How many times a value was written through these parameters, by any path: a widget,
    // --set, a preset, a preset step's animation, a reset, --from. The app compares it from
    // frame to frame to call Demo::paramsChanged() once per change (not the demo's own writes).
    unsigned long writes() const { return writes_; }

private:
    Param& add(const std::string& name, ParamType type, void* target);
    void recordBaseline();
    std::vector<std::unique_ptr<Param>> params_;
    std::vector<Preset> presets_;
    std::vector<std::string> baseline_;  // every value as the last applyPreset / resetAll left it
    unsigned long writes_ = 0;
};

// Levenshtein distance, used for "did you mean" suggestions.
int editDistance(const std::string& a, const std::string& b);
std::string closestOf(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace ms
