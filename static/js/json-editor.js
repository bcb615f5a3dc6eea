// The full set-up as JSON in a text area: edits apply as soon as they parse; syntax
// errors and the API's errors for the set-up are listed under it. Text that does not
// parse stays with its set-up (the store keeps it per entry) until it is fixed.

export class JsonEditor {
  /** `onSetup(value)`: the text parsed to a set-up; `onUnread(text, message)`: it did not (null, null once it does). */
  constructor(textarea, list, { onSetup, onUnread }) {
    this.textarea = textarea;
    this.list = list;
    this.onSetup = onSetup;
    this.onUnread = onUnread;
    this.syntaxError = null;
    this.apiErrors = [];
    this.shown = null; // the set-up last shown
    let timer = 0;
    textarea.addEventListener('input', () => {
      clearTimeout(timer);
      timer = setTimeout(() => this.parse(), 300);
    });
    textarea.addEventListener('blur', () => {
      clearTimeout(timer);
      this.parse();
    });
  }

  parse() {
    const text = this.textarea.value;
    let value;
    try {
      value = JSON.parse(text);
    } catch (e) {
      this.onUnread(text, `JSON: ${e.message}`);
      return;
    }
    if (!value || typeof value !== 'object' || Array.isArray(value)) {
      this.onUnread(text, 'the set-up must be a JSON object');
      return;
    }
    if (this.syntaxError) this.onUnread(null, null);
    if (JSON.stringify(value) !== JSON.stringify(this.shown)) this.onSetup(value);
  }

  /**
   * Shows `setup`, or the text of it that does not parse (`unread`: `{text, message}`);
   * while the user types in the editor only the errors change, unless `force`.
   */
  fill(setup, unread = null, { force = false } = {}) {
    this.shown = setup;
    this.syntaxError = unread ? unread.message : null;
    if (force || document.activeElement !== this.textarea) {
      this.textarea.value = unread ? unread.text : JSON.stringify(setup, null, 2);
    }
    this.renderErrors();
  }

  /** Lists the API's errors of the set-up (`path` relative to the set-up). */
  showErrors(errors) {
    this.apiErrors = errors;
    this.renderErrors();
  }

  renderErrors() {
    const items = [];
    if (this.syntaxError) items.push({ path: null, message: this.syntaxError });
    items.push(...this.apiErrors);
    this.textarea.classList.toggle('invalid', items.length > 0);
    this.list.replaceChildren(
      ...items.map((e) => {
        const li = document.createElement('li');
        if (e.path) {
          const code = document.createElement('code');
          code.textContent = e.path;
          li.append(code, ` ${e.message}`);
        } else {
          li.textContent = e.message;
        }
        return li;
      }),
    );
  }
}
