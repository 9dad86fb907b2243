%YAML:1.
 a:]
<?--
r