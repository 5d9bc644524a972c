/**
 * Tree-sitter grammar of `.contact` files (SPEC §2). It mirrors the EBNF
 * there; tests/tree_sitter.rs holds it to the Rust parser of contact-lint.
 */

const commaSep1 = (rule) => seq(rule, repeat(seq(',', rule)));

// Binding powers, loosest first; `^` binds tighter than unary minus, so
// `-x^2` is `-(x^2)`, and its right side may be negated: `x^-1`.
const KEYWORDS = [
  'sensor',
  'input',
  'output',
  'const',
  'let',
  'state',
  'param',
  'constraint',
  'assume',
];

const PREC = { sum: 1, product: 2, unary: 3, power: 4 };

module.exports = grammar({
  name: 'contact',

  // The Rust lexer skips these (a BOM included) and comments.
  extras: ($) => [/[ \t\r\n\f\uFEFF]/, $.comment],

  // `sensors` is an identifier; `sensor` is not.
  word: ($) => $.identifier,

  // Keywords are reserved everywhere (SPEC §2), not only where a statement
  // may begin: without this, `sensor state` would declare a sensor `state`.
  reserved: {
    global: (_) => KEYWORDS,
  },

  supertypes: ($) => [$._expression],

  rules: {
    source_file: ($) => repeat($._top_level),

    _top_level: ($) =>
      choice(
        $.sensor_declaration,
        $.input_declaration,
        $.output_declaration,
        $.const_declaration,
        $.let_declaration,
        $.state_declaration,
      ),

    sensor_declaration: ($) => seq('sensor', commaSep1(field('name', $.identifier))),
    input_declaration: ($) => seq('input', commaSep1(field('name', $.identifier))),
    output_declaration: ($) => seq('output', commaSep1(field('name', $.identifier))),

    const_declaration: ($) =>
      seq('const', field('name', $.identifier), '=', field('value', $._expression)),

    let_declaration: ($) =>
      seq('let', field('name', $.identifier), '=', field('value', $._expression)),

    state_declaration: ($) =>
      seq(
        'state',
        field('name', $.identifier),
        optional(field('doc', $.string)),
        field('body', $.state_body),
      ),

    state_body: ($) => seq('{', repeat($._member), '}'),

    _member: ($) =>
      choice($.param_declaration, $.let_declaration, $.constraint, $.assumption),

    param_declaration: ($) => seq('param', commaSep1(field('name', $.identifier))),

    constraint: ($) =>
      seq('constraint', field('left', $._expression), '=', field('right', $._expression)),

    // Assumptions compare with the literal zero only (`0`, `0.0`, `0e3`).
    assumption: ($) =>
      seq(
        'assume',
        field('expression', $._expression),
        field('relation', choice('!=', '>', '<')),
        field('zero', $.zero),
      ),

    _expression: ($) =>
      choice(
        $.binary_expression,
        $.unary_expression,
        $.call,
        $.parenthesized_expression,
        $.identifier,
        $.number,
      ),

    binary_expression: ($) =>
      choice(
        ...[
          ['+', PREC.sum],
          ['-', PREC.sum],
          ['*', PREC.product],
          ['/', PREC.product],
        ].map(([op, p]) =>
          prec.left(
            p,
            seq(field('left', $._expression), field('operator', op), field('right', $._expression)),
          ),
        ),
        prec.right(
          PREC.power,
          seq(field('left', $._expression), field('operator', '^'), field('right', $._expression)),
        ),
      ),

    unary_expression: ($) =>
      prec(PREC.unary, seq(field('operator', '-'), field('operand', $._expression))),

    call: ($) =>
      seq(field('function', $.identifier), '(', field('argument', $._expression), ')'),

    parenthesized_expression: ($) => seq('(', $._expression, ')'),

    identifier: (_) => /[\p{XID_Start}_]\p{XID_Continue}*/,

    number: (_) => /[0-9]+(\.[0-9]+)?([eE][+-]?[0-9]+)?/,

    zero: (_) => /0+(\.0+)?([eE][+-]?[0-9]+)?/,

    string: (_) => /"[^"\r\n]*"/,

    comment: (_) => token(seq('//', /[^\r\n]*/)),
  },
});
