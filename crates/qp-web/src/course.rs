//! A package's page inside a learning platform: it finds the platform's SCORM run-time by
//! the standard search (parent frames, then the opener's), starts the attempt, reports each
//! Check (`qp_app::scorm` says which values) and finishes on `pagehide`. It also makes the
//! package a teacher downloads. A missing or failing run-time never stops the page: it is
//! then a plain set that says it is not connected.

use std::cell::RefCell;

use qp_app::course::{Connection, PackageStatus};
use qp_app::scorm::{self, Checked, Course, Package, Version};
use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

/// The run-time the page talks to. It outlives the app: after a lost GPU the page starts a
/// new app, and the attempt goes on.
struct Lms {
    api: JsValue,
    course: Course,
    started_ms: f64,
    /// SCORM 1.2's comments so far (the page's words for each Check).
    comments: String,
    finished: bool,
}

thread_local! {
    static LMS: RefCell<Option<Lms>> = const { RefCell::new(None) };
    /// Whether this page already looked for a run-time (it looks once).
    static LOOKED: RefCell<Option<Connection>> = const { RefCell::new(None) };
}

/// The `content` of the page's `<meta name="…">`, if it has one.
pub fn page_meta(name: &str) -> Option<String> {
    web_sys::window()?
        .document()?
        .query_selector(&format!("meta[name=\"{name}\"]"))
        .ok()??
        .get_attribute("content")
}

/// A window's property `name` when it holds an object; `None` also where reading it throws
/// (a frame of another origin).
fn object_at(on: &JsValue, name: &str) -> Option<JsValue> {
    js_sys::Reflect::get(on, &JsValue::from_str(name))
        .ok()
        .filter(JsValue::is_object)
}

/// The API object `name` in `win` or one of its parents (at most ten frames up).
fn search_up(win: JsValue, name: &str) -> Option<JsValue> {
    let mut at = win;
    for _ in 0..10 {
        if let Some(api) = object_at(&at, name) {
            return Some(api);
        }
        let parent = object_at(&at, "parent")?;
        if js_sys::Object::is(&parent, &at) {
            return None;
        }
        at = parent;
    }
    None
}

/// The standard search: this window and its parents, then the opener and its parents.
fn find_api(version: Version) -> Option<JsValue> {
    let window: JsValue = web_sys::window()?.into();
    let name = version.api_object();
    search_up(window.clone(), name).or_else(|| search_up(object_at(&window, "opener")?, name))
}

/// Calls `method` of `api` with string arguments; its answer as text (`""` when it threw).
fn call(api: &JsValue, method: &str, args: &[&str]) -> String {
    let f = js_sys::Reflect::get(api, &JsValue::from_str(method))
        .ok()
        .and_then(|f| f.dyn_into::<js_sys::Function>().ok());
    let Some(f) = f else {
        return String::new();
    };
    let args: js_sys::Array = args.iter().map(|a| JsValue::from_str(a)).collect();
    match f.apply(api, &args) {
        Ok(v) => v
            .as_string()
            .or_else(|| v.as_bool().map(|b| b.to_string()))
            .or_else(|| v.as_f64().map(|n| n.to_string()))
            .unwrap_or_default(),
        Err(e) => {
            log::warn!("course: {method} threw {e:?}");
            String::new()
        }
    }
}

impl Lms {
    fn get(&self, key: &str) -> String {
        call(&self.api, self.course.version.methods().get, &[key])
    }

    fn set(&self, key: &str, value: &str) {
        if call(&self.api, self.course.version.methods().set, &[key, value]) != "true" {
            let code = call(&self.api, error_method(self.course.version), &[]);
            log::warn!("course: setting {key} to {value:?} was refused (error {code})");
        }
    }

    fn commit(&self) {
        call(&self.api, self.course.version.methods().commit, &[""]);
    }

    fn finish(&mut self) {
        if self.finished {
            return;
        }
        self.finished = true;
        let seconds = (now_ms() - self.started_ms) / 1e3;
        for (key, value) in scorm::values_on_finish(self.course.version, seconds) {
            self.set(&key, &value);
        }
        self.commit();
        call(&self.api, self.course.version.methods().finish, &[""]);
    }
}

fn error_method(version: Version) -> &'static str {
    match version {
        Version::Scorm12 => "LMSGetLastError",
        Version::Scorm2004 => "GetLastError",
    }
}

fn now_ms() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map_or(0.0, |p| p.now())
}

/// Looks for the course's run-time once per page (a package's page only) and starts the
/// attempt. Returns the connection and, on a new launch of an attempt left before, the
/// attempt's link.
pub fn connect() -> (Connection, Option<String>) {
    if let Some(known) = LOOKED.with(|l| l.borrow().clone()) {
        return (known, None);
    }
    let (connection, resume) = match page_meta("qp-course").as_deref().and_then(Course::parse) {
        None => (Connection::None, None),
        Some(course) => start(course),
    };
    LOOKED.with(|l| *l.borrow_mut() = Some(connection.clone()));
    (connection, resume)
}

fn start(course: Course) -> (Connection, Option<String>) {
    let Some(api) = find_api(course.version) else {
        log::warn!("course: no {} run-time found", course.version.name());
        return (Connection::NotConnected, None);
    };
    if call(&api, course.version.methods().initialize, &[""]) != "true" {
        log::warn!("course: the run-time refused to initialise");
        return (Connection::NotConnected, None);
    }
    let mut lms = Lms {
        api,
        course,
        started_ms: now_ms(),
        comments: String::new(),
        finished: false,
    };
    let status = lms.get(scorm::status_key(course.version));
    for (key, value) in scorm::values_on_start(course.version, &status) {
        lms.set(&key, &value);
    }
    if course.version == Version::Scorm12 {
        lms.comments = lms.get("cmi.comments");
    }
    lms.commit();
    let resume = Some(lms.get(course.version.suspend_key())).filter(|s| !s.is_empty());
    LMS.with(|l| *l.borrow_mut() = Some(lms));
    // The page's last moment: the time spent, an exit that keeps the attempt, finish.
    let on_hide = Closure::<dyn FnMut()>::new(|| {
        LMS.with(|l| {
            if let Some(lms) = l.borrow_mut().as_mut() {
                lms.finish();
            }
        });
    });
    if let Some(w) = web_sys::window() {
        let _ = w.add_event_listener_with_callback("pagehide", on_hide.as_ref().unchecked_ref());
    }
    on_hide.forget();
    (Connection::Connected, resume)
}

/// Reports `checks` to the run-time, with `link` (the attempt's state) as its suspend data,
/// then commits.
pub fn report(link: &str, checks: &[Checked]) {
    LMS.with(|l| {
        let mut l = l.borrow_mut();
        let Some(lms) = l.as_mut().filter(|lms| !lms.finished) else {
            return;
        };
        let version = lms.course.version;
        for checked in checks {
            let n = lms
                .get(version.interaction_count_key())
                .parse::<usize>()
                .unwrap_or(0);
            for (key, value) in scorm::values_on_check(version, lms.course.rule, n, checked) {
                lms.set(&key, &value);
            }
            if let Some(line) = scorm::comment_line(version, checked) {
                lms.comments = scorm::comments_with(&lms.comments, &line);
                let comments = lms.comments.clone();
                lms.set("cmi.comments", &comments);
            }
        }
        if link.chars().count() <= version.suspend_limit() {
            lms.set(version.suspend_key(), link);
        } else {
            log::warn!("course: the attempt's link is too long to be kept");
        }
        lms.commit();
    });
}

/// Makes `package` from the single-file page beside this one and downloads it; tells the
/// lesson what became of it.
pub fn make_package(package: Package, ctx: egui::Context, no_page: &'static str) {
    wasm_bindgen_futures::spawn_local(async move {
        let status = match fetch_offline_page().await {
            Some(page) => match package.zip(&page) {
                Ok(zip) => match download(&zip, &package.file_name()) {
                    Ok(()) => PackageStatus::Saved(package.file_name()),
                    Err(e) => PackageStatus::Failed(format!("{e:?}")),
                },
                Err(e) => PackageStatus::Failed(e.to_string()),
            },
            None => PackageStatus::Failed(no_page.to_owned()),
        };
        if let PackageStatus::Failed(why) = &status {
            log::warn!("course: no package: {why}");
        }
        qp_app::course::set_package_status(&ctx, status);
    });
}

/// The text of `quaternion-playground-offline.html` next to this page (none opened from disk).
async fn fetch_offline_page() -> Option<String> {
    let window = web_sys::window()?;
    let url = web_sys::Url::new_with_base(
        "quaternion-playground-offline.html",
        &window.location().href().ok()?,
    )
    .ok()?;
    if !url.protocol().starts_with("http") {
        return None;
    }
    let response = wasm_bindgen_futures::JsFuture::from(window.fetch_with_str(&url.href()))
        .await
        .ok()?
        .dyn_into::<web_sys::Response>()
        .ok()?;
    if !response.ok() {
        return None;
    }
    let text = wasm_bindgen_futures::JsFuture::from(response.text().ok()?)
        .await
        .ok()?;
    text.as_string().filter(|t| t.contains("qp-inline-wasm"))
}

/// Saves `bytes` as the file `name` (a zip) through a link to a blob.
fn download(bytes: &[u8], name: &str) -> Result<(), JsValue> {
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or("no document")?;
    let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type("application/zip");
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob)?;
    let link: web_sys::HtmlAnchorElement = document.create_element("a")?.dyn_into()?;
    link.set_href(&url);
    link.set_download(name);
    link.click();
    // The download has its own copy once started; the blob's URL can go a minute later.
    let revoke = Closure::once_into_js(move || {
        let _ = web_sys::Url::revoke_object_url(&url);
    });
    if let Some(w) = web_sys::window() {
        let _ =
            w.set_timeout_with_callback_and_timeout_and_arguments_0(revoke.unchecked_ref(), 60_000);
    }
    Ok(())
}
