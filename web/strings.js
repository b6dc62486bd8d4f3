// Generated from crates/qp-app/src/i18n.rs (Strings::loader_text): do not edit.
// Refresh it with `UPDATE_SNAPSHOTS=1 cargo test -p qp-app --lib i18n`.
export const loaderText = {
  en: {
    loading: "Loading",
    starting: "Starting…",
    noGpuTitle: "3D drawing is unavailable",
    noGpuWhat: "This browser could create neither a WebGPU device nor a WebGL2 context.",
    noGpuTry: "Try a recent browser (Chrome, Edge, Firefox, Safari), turn on hardware acceleration, or update your graphics drivers.",
    crashTitle: "The app stopped",
    crashWhat: "An internal error stopped the playground.",
    crashTry: "Reload the page. If it happens again, please report it with the detail below.",
    loadTitle: "Loading failed",
    loadWhat: "The WebAssembly module could not be downloaded or compiled.",
    loadTry: "Check the connection and reload the page; a recent browser is required.",
  },
  fr: {
    loading: "Chargement",
    starting: "Démarrage…",
    noGpuTitle: "Le dessin 3D est indisponible",
    noGpuWhat: "Ce navigateur n'a pu créer ni un périphérique WebGPU ni un contexte WebGL2.",
    noGpuTry: "Essayez un navigateur récent (Chrome, Edge, Firefox, Safari), activez l'accélération matérielle, ou mettez à jour les pilotes graphiques.",
    crashTitle: "L'application s'est arrêtée",
    crashWhat: "Une erreur interne a arrêté le playground.",
    crashTry: "Rechargez la page. Si le problème revient, signalez-le avec le détail ci-dessous.",
    loadTitle: "Le chargement a échoué",
    loadWhat: "Le module WebAssembly n'a pas pu être téléchargé ou compilé.",
    loadTry: "Vérifiez la connexion et rechargez la page ; un navigateur récent est nécessaire.",
  },
};
