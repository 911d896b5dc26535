//! documentation/index.html of an FMU: the model's own text and a table of every variable,
//! generated from the same declarations as modelDescription.xml.

use crate::model::Model;
use crate::variables::{Access, Causality, Var};

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

fn causality(v: &Var<impl Model>) -> &'static str {
    match v.causality {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculated parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

pub fn documentation_html<M: Model>() -> Result<String, String> {
    let info = &M::INFO;
    let guid = super::guid::<M>()?;
    let model = M::default();
    let vrs = super::xml::value_references::<M>();
    let vrs3 = super::xml3::value_references::<M>();
    let mut rows = String::new();
    for ((v, vr), vr3) in M::variables().iter().zip(vrs).zip(vrs3) {
        let unit = match (v.unit, v.display_unit) {
            (Some(u), Some(d)) => format!("{} (shown in {})", u.name, d),
            (Some(u), None) => u.name.to_string(),
            _ => String::new(),
        };
        let range = match (v.min, v.max) {
            (None, None) => String::new(),
            (lo, hi) => format!(
                "{} .. {}",
                lo.map(|x| x.to_string()).unwrap_or_else(|| "-inf".into()),
                hi.map(|x| x.to_string()).unwrap_or_else(|| "+inf".into())
            ),
        };
        let ty = match &v.access {
            Access::Enumeration { ty, .. } => {
                let items: Vec<String> =
                    ty.items.iter().map(|(n, name, _)| format!("{n} = {name}")).collect();
                format!("Enumeration {} ({})", ty.name, items.join(", "))
            }
            _ => v.base_type().name().to_string(),
        };
        let start = if v.has_start() { v.format_value(&model) } else { String::new() };
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{} / {}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(&v.name),
            vr,
            vr3,
            escape(&ty),
            causality(v),
            super::xml::variability(v.variability),
            escape(&unit),
            escape(&range),
            escape(&start),
        ));
        rows.push_str(&format!(
            "<tr class=\"desc\"><td></td><td colspan=\"7\">{}</td></tr>\n",
            escape(v.description)
        ));
    }
    Ok(format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{name}</title>
<style>
body {{ font-family: sans-serif; max-width: 70em; margin: 2em auto; line-height: 1.4; }}
table {{ border-collapse: collapse; }} td, th {{ padding: 0.2em 0.6em; text-align: left; vertical-align: top; }}
tr.desc td {{ color: #444; font-size: 90%; border-bottom: 1px solid #ccc; }}
code {{ background: #f4f4f4; }}
</style></head><body>
<h1>{name}</h1>
<p>{desc}</p>
<p>FMI 2.0 and FMI 3.0 Co-Simulation from one library, model identifier <code>{id}</code>, version {version}, GUID (FMI 2.0) and instantiation token (FMI 3.0) <code>{guid}</code>. The two standards number the variables differently: FMI 2.0 from 0 within each base type, FMI 3.0 from 1 across all of them (0 is <code>time</code>); in FMI 3.0 an Enumeration is read and written as an Int64, an Integer as an Int32, a Real as a Float64.</p>
{doc}
<h2>Variables</h2>
<p>Values are in SI units; the display unit is what importers may show. Value references count
within each base type (Real, Integer, Boolean, String; enumerations count as Integer).</p>
<table>
<tr><th>name</th><th>value reference (FMI 2.0 / 3.0)</th><th>type</th><th>causality</th><th>variability</th><th>unit</th><th>range</th><th>start</th></tr>
{rows}</table>
<h2>Errors and the host</h2>
<p>Every value is checked before any is applied: an unknown value reference, a value of the wrong
kind, an output or a fixed parameter set after initialization, NaN, an infinity or a value outside
the declared range is refused with fmi2Error, and the log names the variable, the value and the
range; the previous value stays. A call the FMI 2.0 state machine does not allow in the current
state is refused the same way, naming the function and the state.</p>
<p>Whatever returns fmi2Error (a refused value or call, an unknown reference, a step that could not
be computed, whose state before the step is kept) leaves the instance in the standard's
<em>error</em> state: values can still be read, FMU states taken, restored or serialized, the
logging changed, and fmi2SetFMUstate (with a state taken before) or fmi2Reset bring it back;
anything that would continue the simulation (fmi2DoStep, fmi2Terminate, setting values) is
refused until then. fmi2Discard is not an error: where the model leaves its domain of validity
(an empty battery, for instance) the step stops there, fmi2GetRealStatus(fmi2LastSuccessfulTime)
says when, fmi2GetBooleanStatus(fmi2Terminated) is true, and fmi2Terminate is expected next. An
internal failure never unwinds into the host: it is reported as fmi2Fatal, after which only
fmi2FreeInstance is accepted. Errors always reach the host's logger; the other categories follow
loggingOn and fmi2SetDebugLogging.</p>
{cases}</body></html>
"#,
        name = escape(info.name),
        desc = escape(info.description),
        id = escape(info.identifier),
        version = escape(info.version),
        guid = escape(&guid),
        doc = info.documentation,
        rows = rows,
        cases = cases_html::<M>(),
    ))
}

/// The reference cases: what each runs, where its files are, and a plot of its results.
fn cases_html<M: Model>() -> String {
    if M::CASES.is_empty() {
        return String::new();
    }
    let name = escape(M::INFO.name);
    let mut s = format!(
        "<h2>Reference results</h2>\n<p>Each case is an experiment with inputs over time and the outputs an \
         importer must reproduce, in the files of the FMI Cross-Check, inside this FMU in \
         <code>resources/reference/&lt;case&gt;/</code>: <code>{name}_in.csv</code> (the inputs: linear between \
         rows, a repeated time is a jump, the value after the jump is set at a communication point and held \
         over the step), <code>{name}_ref.csv</code> (the reference results), <code>{name}_ref.opt</code> \
         (start, stop, step, tolerance), <code>parameters.csv</code> (if the case sets any) and \
         <code>ReadMe.txt</code>. The results are this model run through its own FMI layer; fmpy and \
         libcosim reproduce them to 1e-6. The first case is also the FMU's cross-check case.</p>\n"
    );
    for c in M::CASES {
        let params: Vec<String> =
            c.parameters.iter().map(|(n, v)| format!("<code>{n}</code> = {}", v.as_f64())).collect();
        let inputs: Vec<String> = c.inputs.iter().map(|i| format!("<code>{}</code>", i.name)).collect();
        s.push_str(&format!(
            "<h3>{case}</h3>\n<p>{desc}. From {start} s to {stop} s, communication step {step} s; parameters: {params}; \
             inputs: {inputs}.</p>\n<p><img src=\"reference_{case}.svg\" alt=\"reference results of case {case}\"></p>\n",
            case = escape(c.name),
            desc = escape(c.description),
            start = c.start,
            stop = c.stop,
            step = c.step,
            params = if params.is_empty() { "the start values".to_string() } else { params.join(", ") },
            inputs = if inputs.is_empty() { "none".to_string() } else { inputs.join(", ") },
        ));
    }
    s
}
