// The one escape for text put into HTML: every `innerHTML` built from data (labels,
// preset names, server messages) passes its values through `esc`.

const ENTITIES = { '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' };

/** `s` as HTML text (also safe inside a quoted attribute). */
export const esc = (s) => String(s).replace(/[&<>"']/g, (c) => ENTITIES[c]);
