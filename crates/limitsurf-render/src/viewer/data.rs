//! The page's data: flat arrays as base64 of little-endian 32-bit values (what
//! `Float32Array` and `Uint32Array` read back in the browser), and the JSON that carries
//! them inside a `<script type="application/json">`.

use limitsurf::io::base64::encode as base64;

/// `values` as 32-bit floats, base64; `None` when one of them is not finite as an f32
/// (the caller's values are in the page's unit frame, so that means a broken input).
pub(super) fn f32s(values: impl IntoIterator<Item = f64>) -> Option<String> {
    let mut bytes = Vec::new();
    for v in values {
        let x = v as f32;
        if !x.is_finite() {
            return None;
        }
        bytes.extend_from_slice(&x.to_le_bytes());
    }
    Some(base64(&bytes))
}

/// `values` as 32-bit unsigned integers, base64.
pub(super) fn u32s(values: impl IntoIterator<Item = u32>) -> String {
    let bytes: Vec<u8> = values.into_iter().flat_map(u32::to_le_bytes).collect();
    base64(&bytes)
}

/// JSON that is safe inside a `<script>` element: no `<` (so no `</script>` and no
/// `<!--`) and no U+2028/U+2029, each written as its `\u` escape, which JSON reads back
/// as the same character.
pub(super) fn script_safe_json(value: &serde_json::Value) -> String {
    let escapes = [
        ('<', "\\u003c"),
        ('\u{2028}', "\\u2028"),
        ('\u{2029}', "\\u2029"),
    ];
    replace_chars(&value.to_string(), &escapes)
}

/// `text` with `&`, `<`, `>`, `"` and `'` as HTML character references.
pub(super) fn html_escape(text: &str) -> String {
    let escapes = [
        ('&', "&amp;"),
        ('<', "&lt;"),
        ('>', "&gt;"),
        ('"', "&quot;"),
        ('\'', "&#39;"),
    ];
    replace_chars(text, &escapes)
}

fn replace_chars(text: &str, escapes: &[(char, &str)]) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match escapes.iter().find(|(from, _)| *from == c) {
            Some((_, to)) => out.push_str(to),
            None => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arrays_are_little_endian_and_non_finite_floats_are_refused() {
        assert_eq!(u32s([1]), base64(&[1, 0, 0, 0]));
        assert_eq!(f32s([1.0]), Some(base64(&1.0f32.to_le_bytes())));
        assert_eq!(f32s([1.0, f64::NAN]), None);
        assert_eq!(f32s([1e300]), None);
    }

    #[test]
    fn json_cannot_close_its_script_element() {
        let v = serde_json::json!({ "title": "</script><!-- \u{2028}" });
        let text = script_safe_json(&v);
        assert!(!text.contains('<') && !text.contains('\u{2028}'));
        let back: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert_eq!(back, v);
        assert_eq!(html_escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
    }
}
