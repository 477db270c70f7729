import { StateEffect, StateField, type Extension, type Range } from '@codemirror/state';
import { Decoration, EditorView, WidgetType, type DecorationSet } from '@codemirror/view';

// Compile messages written under their line, not only in a hover tooltip: a phone has no
// hover, and a student should read the error where it is without reaching for the mouse.

class MessageWidget extends WidgetType {
  constructor(readonly text: string, readonly severity: 'error' | 'warning') {
    super();
  }
  override eq(other: MessageWidget): boolean {
    return other.text === this.text && other.severity === this.severity;
  }
  toDOM(): HTMLElement {
    const el = document.createElement('div');
    el.className = `lab-code-inline-${this.severity}`;
    el.setAttribute('role', 'note');
    el.textContent = this.text; // driver text: never HTML
    return el;
  }
}

/** Messages to show, as document positions (the end of their line). */
export const setInlineMessages = StateEffect.define<{ pos: number; text: string; severity: 'error' | 'warning' }[]>();

const field = StateField.define<DecorationSet>({
  create: () => Decoration.none,
  update(set, tr) {
    set = set.map(tr.changes);
    for (const e of tr.effects) {
      if (!e.is(setInlineMessages)) continue;
      const ranges: Range<Decoration>[] = e.value.map((m) =>
        Decoration.widget({ widget: new MessageWidget(m.text, m.severity), block: true, side: 1 }).range(m.pos),
      );
      set = Decoration.set(ranges, true);
    }
    return set;
  },
  provide: (f) => EditorView.decorations.from(f),
});

export const inlineMessages: Extension = field;
