#!/usr/bin/perl
# checksums.pl -- "SHA256  PATH" for each file named on the command line (or,
# with -, one per line on standard input), the checksum taken over the file
# without its "# commit:" lines: the list make dist writes and make verify
# checks (a result made at an earlier commit with the same code keeps that
# commit, where a rebuild says its own).  One process for every file.
use strict;
use warnings;
use Digest::SHA;
my @files = @ARGV;
if (@files == 1 && $files[0] eq '-') { @files = <STDIN>; chomp @files; }
for my $f (@files) {
    open(my $fh, '<', $f) or die "checksums.pl: $f: $!\n";
    my $d = Digest::SHA->new(256);
    while (my $l = <$fh>) { $d->add($l) unless $l =~ /^# commit: /; }
    close $fh;
    print $d->hexdigest, "  $f\n";
}
