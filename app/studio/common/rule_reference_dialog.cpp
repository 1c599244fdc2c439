// The rule language reference, built from core::defaultAttributes().
#include "app/studio/common/rule_reference_dialog.h"

#include <QTextBrowser>
#include <QVBoxLayout>

#include "app/studio/common/window_size.h"
#include "core/rules/attributes.h"

namespace samuel::app {

namespace {

QString qs(std::string_view s) {
    return QString::fromUtf8(s.data(), qsizetype(s.size()));
}

// `withNote`: a last column saying more (the sensors': "cyclic").
QString row(const core::AttributeInfo& a, const QString& note, bool withNote = true) {
    return QString(
               "<tr><td><code>%1</code></td><td>%2</td><td align=right>%3</td>"
               "<td align=right>%4</td><td align=right>%5</td>%6</tr>")
        .arg(qs(a.name), qs(a.unit))
        .arg(a.min)
        .arg(a.max)
        .arg(a.step)
        .arg(withNote ? "<td>" + note + "</td>" : QString());
}

}  // namespace

QString RuleReferenceDialog::html() {
    const core::AttributeTable& t = core::defaultAttributes();
    QString s =
        "<h2>The rule language</h2>"
        "<p>A rule set is a list of stimulus-response rules, one per line; <code>#</code> starts "
        "a comment. An optional first line names it: <code>ruleset \"name\"</code>.</p>"
        "<pre>IF &lt;condition&gt; AND &lt;condition&gt; ... THEN &lt;action&gt; [AND "
        "&lt;action&gt;]</pre>"
        "<p>A <b>condition</b> tests one sensor: <code>&lt;</code>, <code>&lt;=</code>, "
        "<code>&gt;</code>, <code>&gt;=</code>, <code>= v</code>, or <code>in [a, b]</code> "
        "(round brackets leave an end out: <code>in (a, b]</code>). A sensor the rule does not "
        "test matches any value; <code>IF true</code> matches always. Values snap to the "
        "sensor's grid and are clamped to its range, with a warning. <code>bearing</code> is "
        "cyclic: <code>bearing in [170, -170]</code> wraps around ±180°. <code>front_</code> is "
        "accepted for <code>forward_</code>.</p>"
        "<p>An <b>action</b> sets <code>speed</code> or <code>turn</code> (or both); an action "
        "no matching rule sets keeps its previous value.</p>"
        "<h3>Sensors</h3><table border=1 cellspacing=0 cellpadding=3>"
        "<tr><th>name</th><th>unit</th><th>from</th><th>to</th><th>grid</th><th>note</th></tr>";
    for (const auto& a : t.attrs) s += row(a, a.cyclic ? "cyclic" : "");
    s += "</table><h3>Actions</h3><table border=1 cellspacing=0 cellpadding=3>"
         "<tr><th>name</th><th>unit</th><th>from</th><th>to</th><th>grid</th></tr>";
    for (const auto& a : t.acts) s += row(a, "", false);
    s += "</table>"
         "<h3>How a rule set decides</h3>"
         "<p>Every second the sensors are read; the rules whose conditions all hold match (if "
         "none does, those with the most conditions holding). For each action the matching rules' "
         "values bid with the strength of their best rule, and the highest bid wins. Strengths "
         "learn from the payoff of each episode (SAMUEL's profit sharing).</p>"
         "<h3>Example</h3><pre>"
         "ruleset \"careful\"\n"
         "# Something close ahead: stop and turn left.\n"
         "IF forward_ir &lt; 10 THEN speed = 0 AND turn = 40\n"
         "# Open floor: head for the goal.\n"
         "IF forward_sonar &gt;= 24 AND bearing in [-10, 10] THEN speed = 5 AND turn = 0\n"
         "IF forward_sonar &gt;= 24 AND bearing &gt; 10 THEN speed = 5 AND turn = 25\n"
         "IF forward_sonar &gt;= 24 AND bearing &lt; -10 THEN speed = 5 AND turn = -25</pre>";
    return s;
}

RuleReferenceDialog::RuleReferenceDialog(QWidget* parent) : QDialog(parent) {
    setWindowTitle("Rule language");
    browser_ = new QTextBrowser;
    browser_->setHtml(html());
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(browser_);
    fitToScreen(this, QSize(640, 600));
}

}  // namespace samuel::app
