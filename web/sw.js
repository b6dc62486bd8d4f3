// The page's service worker: after one visit, the page, its wasm and its assets come from
// this cache, so a link opens again with no network. `cargo xtask dist` writes `dist/sw.js`
// from this file, with the build's version and the files of the page.
const VERSION = "unbuilt";
const FILES = [];
const CACHE = `qp-${VERSION}`;
const SCOPE = new URL("./", self.location).pathname;

// One version's files, all fetched from the server (not its HTTP cache): never a mix of two.
self.addEventListener("install", (event) => {
  event.waitUntil(
    caches.open(CACHE).then((cache) => cache.addAll(FILES.map((f) => new Request(f, { cache: "no-cache" })))),
  );
});

// A new version takes over once no page of the old one is open (they may still fetch its
// files after a lost GPU); then the old cache goes.
self.addEventListener("activate", (event) => {
  event.waitUntil(
    caches.keys().then((keys) => Promise.all(keys.filter((k) => k.startsWith("qp-") && k !== CACHE).map((k) => caches.delete(k)))),
  );
});

// Only the page and its files: every other request goes to the network untouched.
const KEPT = new Set(FILES.map((f) => new URL(f, self.location).href));

self.addEventListener("fetch", (event) => {
  const request = event.request;
  const url = new URL(request.url);
  if (request.method !== "GET" || url.origin !== location.origin) return;
  // The page under any query (?embed, ?lang=fr) is the one page.
  const page = request.mode === "navigate" && (url.pathname === SCOPE || url.pathname === `${SCOPE}index.html`);
  if (!page && !(url.search === "" && KEPT.has(url.href))) return;
  event.respondWith(
    caches
      .open(CACHE)
      .then((cache) => cache.match(page ? "./" : request))
      .then((hit) => hit || fetch(request)),
  );
});
