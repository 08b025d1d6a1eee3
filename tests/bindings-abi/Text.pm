# Text helpers for the readers of tests/check-bindings-abi.pl: a file's text, comments out,
# a bracket's partner, a list split at its top-level separators, an integer literal's value.
package Text;
use strict;
use warnings;

sub slurp {
    my ($path) = @_;
    open(my $fh, '<', $path) or die "check-bindings-abi: cannot read $path: $!\n";
    local $/;
    my $text = <$fh>;
    close $fh;
    return $text;
}

# Block and line comments out. None of the files read has "//" or "/*" inside a string.
sub strip_comments {
    my ($text) = @_;
    $text =~ s{/\*.*?\*/}{ }gs;
    $text =~ s{//[^\n]*}{}g;
    return $text;
}

# The index of the bracket that closes the one at $open, counting only brackets of its kind.
sub block_end {
    my ($text, $open) = @_;
    my $opener = substr($text, $open, 1);
    my $closer = { "(" => ")", "[" => "]", "{" => "}", "<" => ">" }->{$opener};
    my $depth = 0;
    for (my $i = $open; $i < length $text; $i++) {
        my $ch = substr($text, $i, 1);
        $depth++ if $ch eq $opener;
        next unless $ch eq $closer;
        return $i if --$depth == 0;
    }
    die "check-bindings-abi: unbalanced '$opener'\n";
}

# The index of the first $char at or after $from outside (), [] and {} (a statement's end: the
# ';' that is not an array length's).
sub top_level_index {
    my ($text, $char, $from) = @_;
    my $depth = 0;
    for (my $i = $from; $i < length $text; $i++) {
        my $ch = substr($text, $i, 1);
        $depth++ if $ch =~ /[(\[{]/;
        $depth-- if $ch =~ /[)\]}]/;
        return $i if $ch eq $char && $depth == 0;
    }
    die "check-bindings-abi: no '$char' after offset $from\n";
}

# "a, f(b, c), d" -> ("a", "f(b, c)", "d"): split at $sep outside brackets; empty parts dropped.
sub split_top {
    my ($text, $sep) = @_;
    my ($depth, $cur, @parts) = (0, '');
    for (my $i = 0; $i < length $text; $i++) {
        my $ch = substr($text, $i, 1);
        if ($ch eq '-' && substr($text, $i + 1, 1) eq '>') { $cur .= '->'; $i++; next }
        $depth++ if $ch =~ /[(\[{<]/;
        $depth-- if $ch =~ /[)\]}>]/;
        if ($ch eq $sep && $depth == 0) { push @parts, $cur; $cur = ''; next }
        $cur .= $ch;
    }
    push @parts, $cur;
    return grep { /\S/ } map { my $p = $_; $p =~ s/^\s+|\s+$//g; $p } @parts;
}

# An integer literal as C, Rust and C# write it (sign, 0x, _ separators, u/U/l/L or Rust
# i32-style suffixes, parentheses); undef for anything else.
sub int_value {
    my ($literal) = @_;
    my $s = $literal;
    $s =~ s/[\s_]//g;
    1 while $s =~ s/^\((.*)\)$/$1/;
    my ($minus, $digits) = $s =~ /^(-?)(0[xX][0-9a-fA-F]+|\d+)(?:[uUlL]*|[iu](?:8|16|32|64|size))$/ or return undef;
    my $v = $digits =~ /^0[xX]/ ? hex($digits) : $digits + 0;
    return $minus ? -$v : $v;
}

# snake_case -> PascalCase: ik_hint_offset -> IkHintOffset, two_bone_input -> TwoBoneInput.
sub pascal {
    my ($name) = @_;
    return join '', map { ucfirst lc } split /_/, $name;
}

1;
