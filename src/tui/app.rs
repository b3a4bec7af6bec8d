//! The workbench's state and its one state-changing function.
//!
//! [`App`] holds the [`Model`] (the setup being edited, its undo history,
//! the baseline, the derived ride report, the editor and messages) and the
//! tabs (each with its own view state). [`update`] applies one [`Action`];
//! [`handle_key`] turns a key into an action through the [`Keymap`]. Views
//! only read the model.

use std::path::{Path, PathBuf};

use super::action::Action;
pub use super::editor::{EditKey, EditTarget, Editor};
use super::keymap::{Key, Keymap, Mode};
use super::optional::{self, Addable};
use super::results::{self, PanelScenario, Results};
use super::setup_rows::edit_message;
use super::setup_rows::{self, SetupRow, parse_typed, setup_rows};
use super::tabs::{Tab, registry};
use super::worker::Worker;
use crate::handling::LoadedTyres;
use crate::kinematics::Resolved;
use crate::ride::{RideReport, ride_report};
use crate::setup::SetupOrigin;
use crate::setup::{EMBEDDED_DEFAULT_NAME, Setup, SetupDocument};
use crate::sheet::build_sheet;
use crate::sheet::export::{SheetFormat, render, write_output};

/// A status message.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Message {
    pub text: String,
    /// True for a refusal or failure (drawn in red).
    pub error: bool,
    /// The row id it is about, shown inline on the Setup tab.
    pub field: Option<String>,
}

/// A yes/no question.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Question {
    /// Quit although there are unsaved changes.
    QuitUnsaved,
    /// Replace the existing file the sheet export names (`Model::pending_export`).
    OverwriteExport,
}

/// The setup marked as baseline, its ride report and its results panel.
#[derive(Debug, Clone)]
pub struct Baseline {
    pub setup: Setup,
    /// The baseline through the resolution stage (`None` if it does not resolve).
    pub resolved: Option<Resolved>,
    pub ride: Option<RideReport>,
    /// The Setup tab's results of the baseline (the panel's deltas).
    pub results: Results,
}

/// Everything the views draw from, except per-tab view state.
#[derive(Debug)]
pub struct Model {
    /// The setup being edited, with its TOML text.
    pub doc: SetupDocument,
    /// Where `ctrl-s` saves; `None` for the embedded default.
    pub path: Option<PathBuf>,
    saved_text: String,
    undo: Vec<SetupDocument>,
    redo: Vec<SetupDocument>,
    /// Counts setup changes (edits, undo, redo); keys worker jobs.
    pub revision: u64,
    /// The current setup through the resolution stage (run once per edit:
    /// `kinematics::resolve`), or why it does not resolve. Every tab's
    /// analysis takes this.
    pub resolved: Result<Resolved, String>,
    /// The ride report of the current setup, or why it cannot be computed.
    pub ride: Result<RideReport, String>,
    /// The setup rows of the current setup (Setup tab, edits).
    pub rows: Vec<SetupRow>,
    /// The setup marked as baseline (`b`), which the tabs compare against; `None` until marked.
    pub baseline: Option<Baseline>,
    /// The one-line editor while text is being entered (a field value, a path, the filter).
    pub editor: Option<Editor>,
    /// The latest status-line message (shown until another replaces it).
    pub message: Option<Message>,
    /// The yes/no question awaiting an answer; while it is open, actions other
    /// than confirm, cancel and quit (which cancels) are ignored.
    pub question: Option<Question>,
    /// The key-binding help popup is open.
    pub show_help: bool,
    /// The warnings popup is open.
    pub show_warnings: bool,
    /// The setup's warnings, in full (status line count, `w` popup).
    pub warnings: Vec<String>,
    /// The Setup tab's results panel of the current setup.
    pub results: Results,
    /// The panel's road on its frequency grid, sampled again only when the
    /// setup's own road changes.
    panel_scenario: Option<Result<PanelScenario, String>>,
    /// The setup's tyres, read again only when a tyre file or scaling changes.
    tyres: Option<LoadedTyres>,
    /// The Setup tab's name filter (empty: all rows).
    pub filter: String,
    /// Optional fields and sections the setup could add (`+` rows).
    pub addable: Vec<Addable>,
    /// The background thread that runs the tabs' longer computations.
    pub worker: Worker,
    /// Counts baseline marks and clears, so tabs that compare against the
    /// baseline recompute when it changes.
    pub baseline_generation: u64,
    /// A sheet export waiting for the answer to [`Question::OverwriteExport`].
    pub pending_export: Option<(PathBuf, SheetFormat)>,
}

impl Model {
    fn new(doc: SetupDocument, path: Option<PathBuf>) -> Model {
        let saved_text = doc.text();
        let mut model = Model {
            doc,
            path,
            saved_text,
            undo: Vec::new(),
            redo: Vec::new(),
            revision: 0,
            resolved: Err(String::new()),
            ride: Err(String::new()),
            rows: Vec::new(),
            baseline: None,
            editor: None,
            message: None,
            question: None,
            show_help: false,
            show_warnings: false,
            warnings: Vec::new(),
            results: Results::empty(),
            panel_scenario: None,
            tyres: None,
            filter: String::new(),
            addable: Vec::new(),
            worker: Worker::new(),
            baseline_generation: 0,
            pending_export: None,
        };
        model.recompute();
        model
    }

    /// The validated setup.
    pub fn setup(&self) -> &Setup {
        self.doc.setup()
    }

    /// The resolved current setup, or why it does not resolve.
    pub fn resolved(&self) -> Result<&Resolved, String> {
        self.resolved.as_ref().map_err(Clone::clone)
    }

    /// Where the setup came from, to resolve its relative tyre files: the
    /// document's own origin, so an undo past a save-as (whose document's
    /// tyre files are relative to the old folder) still finds them.
    pub fn origin(&self) -> SetupOrigin {
        self.doc.origin().clone()
    }

    /// Where an export goes unless the user types another path: beside the
    /// setup file as `STEM_sheet.EXT`, or `setup_sheet.EXT` for the embedded default.
    pub fn default_export_path(&self, format: SheetFormat) -> PathBuf {
        let name = |stem: &str| format!("{stem}_sheet.{}", format.extension());
        match &self.path {
            Some(p) => p.with_file_name(name(&p.file_stem().map_or("setup".into(), |s| s.to_string_lossy()))),
            None => PathBuf::from(name("setup")),
        }
    }

    /// Export the current setup's sheet (the same bytes as `setupbench
    /// sheet`) to `path`; an existing file only with `overwrite`. The
    /// outcome goes to the status line.
    fn export_sheet(&mut self, path: &Path, format: SheetFormat, overwrite: bool) {
        let source = self.path.as_ref().map_or(EMBEDDED_DEFAULT_NAME.to_string(), |p| p.display().to_string());
        let written = self
            .resolved()
            .map_err(crate::sheet::SheetError::Internal)
            .and_then(|setup| build_sheet(setup, &self.origin(), &source))
            .and_then(|sheet| render(sheet, None, format))
            .and_then(|bytes| write_output(path, &bytes, overwrite));
        match written {
            Ok(()) => self.info(format!("sheet exported to {} ({})", path.display(), format.extension())),
            Err(e) => self.refuse(format!("sheet not exported: {e}"), None),
        }
    }

    /// True when the setup differs from the file as last read or saved.
    pub fn is_dirty(&self) -> bool {
        self.doc.text() != self.saved_text
    }

    /// Number of edits that can be undone.
    pub fn undo_depth(&self) -> usize {
        self.undo.len()
    }

    fn recompute(&mut self) {
        self.resolved = crate::kinematics::resolve(self.doc.setup()).map_err(|e| e.to_string());
        self.ride = self.resolved.clone().and_then(|r| ride_report(&r).map_err(|e| e.to_string()));
        let rows = setup_rows(self.doc.setup());
        // The `+` rows depend on which fields exist, not on their values:
        // recomputed (one validation per candidate) only when that changes.
        let structure_changed =
            rows.len() != self.rows.len() || rows.iter().zip(&self.rows).any(|(a, b)| a.path != b.path);
        self.rows = rows;
        if structure_changed {
            let present: Vec<String> = self.rows.iter().map(|r| r.path.clone()).collect();
            self.addable = optional::addable(&self.doc, &present);
        }
        let origin = self.origin();
        let setup = self.doc.setup();
        match &mut self.tyres {
            Some(tyres) => tyres.refresh(setup, &origin),
            None => self.tyres = Some(LoadedTyres::load(setup, &origin)),
        }
        let scenario = PanelScenario::refreshed(self.panel_scenario.take(), setup);
        self.results = Results::compute(&self.resolved, self.ride.clone(), &scenario);
        self.panel_scenario = Some(scenario);
        self.warnings = results::warnings(&self.resolved, self.tyres.as_ref());
    }

    /// Add the absent optional field or section `path` (a `+` row) with
    /// its shipped starting value, as one undoable edit.
    pub fn add_optional(&mut self, path: &str) -> bool {
        let Some(a) = self.addable.iter().find(|a| a.path == path).cloned() else {
            self.refuse(format!("{path}: not an optional field this setup can add"), None);
            return false;
        };
        let added = self.edit(path, |doc, _| doc.set_item(&a.path, a.item.clone()).map_err(|e| edit_message(&e)));
        if added {
            self.info(format!("added {path} with {}'s values: edit them, u undoes", a.source));
        }
        added
    }

    /// Add what the user typed as `PATH = VALUE`, validated like the file.
    pub fn add_typed(&mut self, text: &str) -> bool {
        match optional::parse_assignment(text) {
            Ok((path, item)) => {
                let added = self.edit(&path, |doc, _| doc.set_item(&path, item).map_err(|e| edit_message(&e)));
                if added {
                    self.info(format!("added {path}: u undoes"));
                }
                added
            }
            Err(reason) => {
                self.refuse(format!("not added: {reason}"), None);
                false
            }
        }
    }

    /// Remove the field `path`; when the setup needs it, its innermost
    /// optional section instead (a bump stop's gap goes with its rate). A
    /// required field is refused with the loader's reason.
    pub fn remove_field(&mut self, path: &str) -> bool {
        let mut candidate = Some(path);
        let mut first_reason = None;
        while let Some(p) = candidate {
            let mut doc = self.doc.clone();
            match doc.remove(p) {
                Ok(()) => {
                    let before = std::mem::replace(&mut self.doc, doc);
                    self.undo.push(before);
                    self.redo.clear();
                    self.changed();
                    let with =
                        if p == path { String::new() } else { format!(" (its fields go together: {path} with it)") };
                    self.info(format!("removed {p}{with}: u undoes"));
                    return true;
                }
                Err(e) => {
                    first_reason.get_or_insert_with(|| edit_message(&e));
                }
            }
            candidate = p.rsplit_once('.').map(|(parent, _)| parent);
        }
        let reason = first_reason.unwrap_or_default();
        self.refuse(format!("not removed: {reason}"), Some(path.to_string()));
        false
    }

    /// The row with id `id`.
    pub fn row(&self, id: &str) -> Option<&SetupRow> {
        self.rows.iter().find(|r| r.id() == id)
    }

    /// Show `text` in the status line.
    pub(crate) fn info(&mut self, text: impl Into<String>) {
        self.message = Some(Message { text: text.into(), error: false, field: None });
    }

    /// Show a refusal or failure in the status line (red).
    pub(crate) fn refuse(&mut self, text: impl Into<String>, field: Option<String>) {
        self.message = Some(Message { text: text.into(), error: true, field });
    }

    /// Apply an edit of the document; on success it joins the undo history.
    fn edit(&mut self, id: &str, change: impl FnOnce(&mut SetupDocument, &[SetupRow]) -> Result<(), String>) -> bool {
        let before = self.doc.clone();
        match change(&mut self.doc, &self.rows) {
            Ok(()) => {
                if self.doc.text() != before.text() {
                    self.undo.push(before);
                    self.redo.clear();
                    self.changed();
                }
                let shown = self.row(id).map(setup_rows::value_text).unwrap_or_default();
                self.info(format!("{id} = {shown}"));
                true
            }
            Err(reason) => {
                let old = self.row(id).map(setup_rows::value_text).unwrap_or_default();
                self.refuse(format!("refused: {reason} (kept {old})"), Some(id.to_string()));
                false
            }
        }
    }

    fn changed(&mut self) {
        self.revision += 1;
        self.recompute();
    }

    /// Set the field `id` from typed `text` (unit optional: without one it
    /// is read in the field's display unit). Refused input leaves the setup
    /// unchanged and sets an error message naming the reason.
    pub fn set_field_text(&mut self, id: &str, text: &str) -> bool {
        let Some(row) = self.row(id).cloned() else {
            self.refuse(format!("{id}: no such field"), None);
            return false;
        };
        match row.dimension() {
            Some(dimension) => match parse_typed(text, dimension) {
                Ok(si) => {
                    let hint = setup_rows::percent_hint(text, dimension);
                    self.edit(id, |doc, rows| {
                        setup_rows::set_row(doc, rows, &row, si).map_err(|r| format!("{r}{hint}"))
                    })
                }
                Err(reason) => {
                    let old = super::setup_rows::value_text(&row);
                    self.refuse(format!("refused: {reason} (kept {old})"), Some(id.to_string()));
                    false
                }
            },
            None if row.value.is_some() => self.edit(id, |doc, _| setup_rows::set_text(doc, &row, text)),
            None => {
                self.refuse(format!("{id} is a section, not a value"), None);
                false
            }
        }
    }

    /// Set the quantity field `id` to `si` [SI unit of the field].
    pub fn set_field_si(&mut self, id: &str, si: f64) -> bool {
        let Some(row) = self.row(id).cloned() else { return false };
        self.edit(id, |doc, rows| setup_rows::set_row(doc, rows, &row, si))
    }

    /// Set the setup keys `(dotted path, value)` as ONE undoable edit,
    /// validated once after all are set (an adjuster's position with the
    /// field it drives); `what` names the change in the status line.
    pub fn set_keys(&mut self, what: &str, keys: &[(String, toml_edit::Value)]) -> bool {
        self.edit(what, |doc, _| doc.set_all(keys).map_err(|e| e.to_string()))
    }

    /// Set several quantity fields `(id, si)` [SI unit of each field] as
    /// ONE undoable edit (one undo restores them all); all or nothing: a
    /// refused value leaves the setup unchanged. `what` names the change in
    /// the status line.
    pub fn set_fields_si(&mut self, what: &str, changes: &[(String, f64)]) -> bool {
        let applied = self.edit(what, |doc, rows| {
            let mut next = doc.clone();
            for (id, si) in changes {
                let row = rows.iter().find(|r| r.id() == *id).ok_or_else(|| format!("{id}: no such field"))?;
                setup_rows::set_row(&mut next, rows, row, *si).map_err(|e| format!("{id}: {e}"))?;
            }
            *doc = next;
            Ok(())
        });
        if applied {
            self.info(format!("{what}: {} values set (one undo restores them)", changes.len()));
        }
        applied
    }

    fn undo(&mut self) {
        match self.undo.pop() {
            Some(doc) => {
                self.redo.push(std::mem::replace(&mut self.doc, doc));
                self.changed();
                self.info("undone");
            }
            None => self.info("nothing to undo"),
        }
    }

    fn redo(&mut self) {
        match self.redo.pop() {
            Some(doc) => {
                self.undo.push(std::mem::replace(&mut self.doc, doc));
                self.changed();
                self.info("redone");
            }
            None => self.info("nothing to redo"),
        }
    }

    fn save_to(&mut self, path: &Path, overwrite: bool) {
        match self.doc.save(path, overwrite) {
            Ok(()) => {
                self.saved_text = self.doc.text();
                self.path = Some(path.to_path_buf());
                self.info(format!("saved {}", path.display()));
            }
            Err(e) => self.refuse(format!("not saved: {e}"), None),
        }
    }
}

/// The workbench: model, tabs and key bindings.
///
/// Only the shown tab recomputes when the setup or the baseline changes;
/// the others are marked stale and recompute when they are shown
/// ([`App::show_tab`]), so a keystroke costs one tab's job, not every tab's.
pub struct App {
    /// Everything the views draw from, except per-tab view state.
    pub model: Model,
    /// The tabs in display order (`tabs::registry`), each with its own view state.
    pub tabs: Vec<Box<dyn Tab>>,
    /// Index of the shown tab (change it through [`App::show_tab`]).
    pub active: usize,
    /// The key bindings in force (the embedded defaults merged with the user's file).
    pub keymap: Keymap,
    /// Set when the user has quit.
    pub should_quit: bool,
    /// Tabs whose results are older than the setup or the baseline.
    stale: Vec<bool>,
}

impl App {
    /// A workbench on `doc`, saving to `path` (none for the embedded default).
    pub fn new(doc: SetupDocument, path: Option<PathBuf>, keymap: Keymap) -> App {
        let tabs = registry();
        let stale = vec![true; tabs.len()];
        let mut app = App { model: Model::new(doc, path), tabs, active: 0, keymap, should_quit: false, stale };
        app.show_tab(0);
        app
    }

    /// Show tab `i`, recomputing it first if the setup or the baseline
    /// changed since it last did.
    pub fn show_tab(&mut self, i: usize) {
        self.active = i;
        if std::mem::take(&mut self.stale[i]) {
            self.tabs[i].setup_changed(&mut self.model);
        }
    }

    /// The setup or the baseline changed: the shown tab recomputes now,
    /// the others when next shown.
    fn setup_changed(&mut self) {
        self.stale.fill(true);
        self.show_tab(self.active);
    }

    /// The input mode keys are looked up in.
    pub fn mode(&self) -> Mode {
        if self.model.question.is_some() {
            Mode::Confirm
        } else if self.model.editor.is_some() {
            Mode::Edit
        } else {
            Mode::Normal
        }
    }

    /// Title of the shown tab.
    pub fn active_title(&self) -> &'static str {
        self.tabs[self.active].title()
    }

    /// Show the tab that has the setup field `id` and select it there.
    pub fn select_row(&mut self, id: &str) -> bool {
        for (i, tab) in self.tabs.iter_mut().enumerate() {
            if tab.select_field(&self.model, id) {
                self.show_tab(i);
                return true;
            }
        }
        false
    }

    /// Select the tab titled `title`; false if there is none.
    pub fn select_tab(&mut self, title: &str) -> bool {
        match self.tabs.iter().position(|t| t.title().eq_ignore_ascii_case(title)) {
            Some(i) => {
                self.show_tab(i);
                true
            }
            None => false,
        }
    }
}

/// Turn a key into an action through the keymap and apply it. In the
/// editor, unbound characters are typed; while browsing, an unbound digit
/// or `.` opens the editor with it.
pub fn handle_key(app: &mut App, key: Key) {
    if app.model.show_help || app.model.show_warnings {
        app.model.show_help = false;
        app.model.show_warnings = false;
        return;
    }
    let mode = app.mode();
    let action = match app.keymap.lookup(mode, &key) {
        Some(action) => Some(action.clone()),
        None => match (mode, key.typed_char()) {
            (Mode::Edit, Some(c)) => Some(Action::Input(c)),
            (Mode::Normal, Some(c)) if c.is_ascii_digit() || c == '.' => Some(Action::Input(c)),
            _ => None,
        },
    };
    if let Some(action) = action {
        update(app, action);
    }
}

/// Apply one action to the app.
pub fn update(app: &mut App, action: Action) {
    let (revision, generation) = (app.model.revision, app.model.baseline_generation);
    apply(app, action);
    app.model.worker.poll();
    if app.model.revision != revision || app.model.baseline_generation != generation {
        app.setup_changed();
    }
}

fn apply(app: &mut App, action: Action) {
    let model = &mut app.model;
    if let Some(question) = model.question {
        match (question, action) {
            (Question::QuitUnsaved, Action::Confirm) => app.should_quit = true,
            (Question::OverwriteExport, Action::Confirm) => {
                model.question = None;
                if let Some((path, format)) = model.pending_export.take() {
                    model.export_sheet(&path, format, true);
                }
            }
            (Question::OverwriteExport, Action::Cancel | Action::CancelEdit | Action::Quit) => {
                model.question = None;
                if let Some((path, _)) = model.pending_export.take() {
                    model.info(format!("sheet not exported: {} kept as it was", path.display()));
                }
            }
            (_, Action::Cancel | Action::CancelEdit | Action::Quit) => model.question = None,
            _ => {}
        }
        return;
    }
    if model.show_help || model.show_warnings {
        model.show_help = false;
        model.show_warnings = false;
        return;
    }
    if model.editor.is_some() {
        edit_action(app, action);
        return;
    }
    match action {
        Action::Quit if model.is_dirty() => model.question = Some(Question::QuitUnsaved),
        Action::Quit => app.should_quit = true,
        Action::NextTab => app.show_tab((app.active + 1) % app.tabs.len()),
        Action::PrevTab => app.show_tab((app.active + app.tabs.len() - 1) % app.tabs.len()),
        Action::Undo => model.undo(),
        Action::Redo => model.redo(),
        Action::MarkBaseline => {
            model.baseline = Some(Baseline {
                setup: model.setup().clone(),
                resolved: model.resolved.clone().ok(),
                ride: model.ride.clone().ok(),
                results: model.results.clone(),
            });
            model.baseline_generation += 1;
            model.info("baseline marked: values show their delta to it");
        }
        Action::ClearBaseline => {
            model.baseline = None;
            model.baseline_generation += 1;
            model.info("baseline cleared");
        }
        Action::Save => match model.path.clone() {
            Some(path) => model.save_to(&path, true),
            None => model.editor = Some(Editor::new(EditTarget::SavePath)),
        },
        Action::ToggleHelp => model.show_help = true,
        Action::ToggleWarnings => model.show_warnings = true,
        Action::ExportSheet => {
            model.editor = Some(Editor::prefilled(EditTarget::ExportFormat, SheetFormat::Html.extension()))
        }
        Action::Filter => {
            if let Some(i) = app.tabs.iter().position(|t| t.title() == "Setup") {
                app.show_tab(i);
            }
            app.model.editor = Some(Editor::prefilled(EditTarget::Filter, app.model.filter.clone()));
        }
        other => {
            let tab = &mut app.tabs[app.active];
            tab.update(&mut app.model, &other);
        }
    }
}

fn edit_action(app: &mut App, action: Action) {
    let model = &mut app.model;
    let Some(editor) = model.editor.as_mut() else { return };
    let key = match action {
        Action::Backspace => Some(EditKey::Backspace),
        Action::DeleteForward => Some(EditKey::Delete),
        Action::CursorLeft => Some(EditKey::Left),
        Action::CursorRight => Some(EditKey::Right),
        Action::Home => Some(EditKey::Home),
        Action::End => Some(EditKey::End),
        _ => None,
    };
    match action {
        Action::Input(c) => editor.insert(c),
        _ if key.is_some() => editor.apply(key.unwrap_or(EditKey::End)),
        Action::CancelEdit | Action::Cancel => {
            if editor.target == EditTarget::Filter {
                model.filter.clear();
            }
            model.editor = None;
            return;
        }
        Action::SubmitEdit => {
            let Some(editor) = model.editor.take() else { return };
            submit(model, editor);
            return;
        }
        _ => return,
    }
    // The filter applies while it is typed.
    if let Some(Editor { target: EditTarget::Filter, .. }) = &model.editor {
        model.filter = model.editor.as_ref().map(|e| e.text().trim().to_string()).unwrap_or_default();
    }
}

fn submit(model: &mut Model, editor: Editor) {
    let text = editor.text().trim().to_string();
    let text = text.as_str();
    match editor.target {
        EditTarget::Filter if text.is_empty() => model.filter.clear(),
        EditTarget::Filter => {
            let n = model.rows.iter().filter(|r| r.value.is_some() && setup_rows::matches(r, text)).count();
            model.filter = text.to_string();
            model.info(format!("filter {text:?}: {n} fields (/ then esc clears)"));
        }
        EditTarget::ExportFormat | EditTarget::ExportPath(_) if text.is_empty() => {
            model.info("nothing typed: sheet not exported")
        }
        _ if text.is_empty() => model.info("nothing typed: value kept"),
        EditTarget::ExportFormat => match SheetFormat::from_name(text) {
            Some(format) => {
                let path = model.default_export_path(format).display().to_string();
                model.editor = Some(Editor::prefilled(EditTarget::ExportPath(format), path));
            }
            None => model.refuse(format!("sheet not exported: format {text:?} is not md, html, csv or json"), None),
        },
        EditTarget::ExportPath(format) => {
            let path = PathBuf::from(text);
            if path.exists() {
                model.pending_export = Some((path, format));
                model.question = Some(Question::OverwriteExport);
            } else {
                model.export_sheet(&path, format, false);
            }
        }
        EditTarget::Field(id) => {
            model.set_field_text(&id, text);
        }
        EditTarget::AddField => {
            model.add_typed(text);
        }
        EditTarget::SavePath => model.save_to(Path::new(text), false),
        EditTarget::PadTargets => super::tabs::pad::solve_typed_targets(model, text),
    }
}
