// ESLint (flat config): the page's sources run in the browser, the build and the unit tests in
// node. `npm run lint`; the bundle it builds into labkit/live/web/ is not linted.
import js from "@eslint/js";
import globals from "globals";

export default [
  { ignores: ["node_modules/", "../labkit/"] },
  js.configs.recommended,
  {
    files: ["src/**/*.js"],
    languageOptions: { ecmaVersion: 2020, sourceType: "module", globals: globals.browser },
  },
  {
    files: ["test/iwer-entry.js"],
    languageOptions: { sourceType: "module", globals: globals.browser },
  },
  {
    files: ["build.mjs", "eslint.config.js", "test/unit/**/*.js"],
    languageOptions: { ecmaVersion: 2022, sourceType: "module", globals: globals.node },
  },
  {
    rules: {
      "no-unused-vars": ["error", { argsIgnorePattern: "^_", varsIgnorePattern: "^_" }],
      eqeqeq: "error",
      "prefer-const": "error",
      "no-var": "error",
    },
  },
];
