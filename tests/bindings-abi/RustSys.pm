# Reads the Rust binding's raw layer, bindings/rust/mfp-sys/src/*.rs, into Header.pm's model (the
# Rust names are the C names): pub const MFP_*: T = V; (a struct size written as where a field
# ends, (offset_of!(S, F) + size_of::<T>()) as u32, into layouts { MFP_X => { struct, field,
# type } }, as Header.pm reads mfp.h's offsetof + sizeof); every #[repr(C)] pub struct with its
# fields in order (one whose fields all start with _ is an opaque handle); pub type X = T; the
# fns of its extern "C" blocks. Each item remembers its file, for the checker's messages.
# Types are brought to Header.pm's spelling: paths (core::ffi::, super::) dropped, c_void ->
# void, no return type -> void, Option<unsafe extern "C" fn(a: A) -> R> -> fn(A) -> R (a C
# function pointer may be NULL), [T; N] with N's value.
package RustSys;
use strict;
use warnings;
use Text;

sub read {
    my ($dir) = @_;
    my $m = { dir => $dir, consts => {}, structs => {}, opaque => {}, typedefs => {}, funcs => {},
              layouts => {}, file => {}, errors => [] };
    my @files = sort glob("$dir/*.rs");
    my %text = map { $_ => Text::strip_comments(Text::slurp($_)) } @files;
    my @layouts;
    for my $file (@files) {
        my $t = $text{$file};
        while ($t =~ /pub\s+const\s+(MFP_\w+)\s*:\s*[^=]+=\s*/g) {
            my ($name, $start) = ($1, pos($t));
            my $value = substr($t, $start, Text::top_level_index($t, ';', $start) - $start) =~ s/\s+/ /gr;
            $m->{file}{$name} = $file;
            if ($value =~ /^\( ?offset_of! ?\( ?(\w+) ?, ?(\w+) ?\) ?\+ ?(?:(?:core|std)::mem::)?size_of::<(.+)> ?\( ?\) ?\) ?as u32$/) {
                push @layouts, [$name, $1, $2, $3];
                next;
            }
            $m->{consts}{$name} = Text::int_value($value);
            push @{ $m->{errors} }, "$file: $name = '$value' is not an integer literal" unless defined $m->{consts}{$name};
        }
    }
    # After every constant: an array's length may be one.
    $m->{layouts}{ $_->[0] } = { struct => $_->[1], field => $_->[2], type => rust_type($m, $_->[3]) } for @layouts;
    for my $file (@files) {
        my $t = $text{$file};
        while ($t =~ /pub\s+type\s+(\w+)\s*=\s*([^;]+);/g) {
            $m->{typedefs}{$1} = rust_type($m, $2);
            $m->{file}{$1} = $file;
        }
        while ($t =~ /#\[repr\(C\)\]\s*(?:#\[[^\]]*\]\s*)*pub\s+struct\s+(\w+)\s*\{/g) {
            my ($name, $open) = ($1, pos($t) - 1);
            my $body = substr($t, $open + 1, Text::block_end($t, $open) - $open - 1);
            my @fields = map { /^(?:pub(?:\([^)]*\))?\s+)?(\w+)\s*:\s*(.+)$/s ? [$1, $2] : () }
                         Text::split_top($body, ',');
            $m->{file}{$name} = $file;
            if (@fields && !grep { $_->[0] !~ /^_/ } @fields) { $m->{opaque}{$name} = 1; next }
            $m->{structs}{$name} = [map { [$_->[0], rust_type($m, $_->[1])] } @fields];
        }
        while ($t =~ /extern\s+"C"\s*\{/g) {
            my $open = pos($t) - 1;
            my $block = substr($t, $open + 1, Text::block_end($t, $open) - $open - 1);
            read_fn($m, $file, $_) for Text::split_top($block, ';');
        }
    }
    return $m;
}

sub read_fn {
    my ($m, $file, $decl) = @_;
    $decl =~ /^\s*pub\s+fn\s+(\w+)\s*\(/ or return;
    my ($name, $open) = ($1, $+[0] - 1);
    my $close = Text::block_end($decl, $open);
    my $ret = substr($decl, $close + 1) =~ /->\s*(.+?)\s*$/s ? $1 : '()';
    $m->{funcs}{$name} = { ret => rust_type($m, $ret),
                           params => [param_types($m, substr($decl, $open + 1, $close - $open - 1))] };
    $m->{file}{$name} = $file;
}

sub param_types {
    my ($m, $params) = @_;
    # "name: T" -> T
    return map { rust_type($m, s/^\s*\w+\s*:(?!:)\s*//r) } Text::split_top($params, ',');
}

sub rust_type {
    my ($m, $t) = @_;
    $t =~ s/\s+/ /g;
    $t =~ s/^ | $//g;
    $t =~ s/\b(?:core|std)::ffi:://g;
    $t =~ s/\b(?:super|crate)::(?:\w+::)*//g;
    return 'void' if $t eq '()' || $t eq 'c_void';
    if ($t =~ /^Option ?< ?(?:unsafe )?extern "C" fn ?\((.*)\)(?: ?-> ?(.*?))? ?>$/) {
        my ($params, $ret) = ($1, $2 // '()');
        return 'fn(' . join(', ', param_types($m, $params)) . ') -> ' . rust_type($m, $ret);
    }
    return "*$1 " . rust_type($m, $2) if $t =~ /^\*(const|mut) (.*)$/;
    if ($t =~ /^\[(.*);\s*(\w+)\s*\]$/) {
        my ($elem, $len) = ($1, $2);
        my $n = Text::int_value($len) // $m->{consts}{$len};
        push @{ $m->{errors} }, "array length '$len' of [$elem; $len] is not a number" unless defined $n;
        return '[' . rust_type($m, $elem) . '; ' . ($n // $len) . ']';
    }
    return $t;
}

1;
